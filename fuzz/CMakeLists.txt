# The loader fuzzer (issue 8): clang's libFuzzer with ASan and UBSan. Only
# built in a separate clang tree (tools/fuzz.sh configures it with
# -DVSL_FUZZ=ON); the normal build never needs clang.
add_executable(vsl-fuzz-loader scene_loader_fuzz.cpp)
target_link_libraries(vsl-fuzz-loader PRIVATE vsl_scene)
target_compile_options(vsl-fuzz-loader PRIVATE -fsanitize=fuzzer)
target_link_options(vsl-fuzz-loader PRIVATE -fsanitize=fuzzer)
set_target_properties(vsl-fuzz-loader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Seeds only encoders can make (Draco, meshopt), written by tools/fuzz.sh.
add_executable(vsl-fuzz-seeds compressed_seeds.cpp)
target_include_directories(vsl-fuzz-seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(vsl-fuzz-seeds PRIVATE vsl_core vsl_draco meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json)
set_target_properties(vsl-fuzz-seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
