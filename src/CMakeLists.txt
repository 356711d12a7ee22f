# One static library per layer; each links only the layers under it:
# core -> scene -> host/gpu -> render -> view/bench -> app.
function(vsl_layer name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "/main\\.cpp$")
  add_library(vsl_${name} STATIC ${srcs})
  target_include_directories(vsl_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

vsl_layer(core)
target_include_directories(vsl_core PUBLIC ${GLM_INCLUDE_DIR} ${CMAKE_SOURCE_DIR}/shaders)
target_include_directories(vsl_core PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(vsl_core PUBLIC OpenEXR::OpenEXR Threads::Threads)
target_compile_definitions(vsl_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

# Draco in a shared library of its own that exports only vsl's calls: Debian's
# libdraco carries a second tinygltf, which must not override libtinygltf.
add_library(vsl_draco SHARED draco/draco_decode.cpp draco/draco_encode.cpp)
target_include_directories(vsl_draco PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vsl_draco PRIVATE draco::draco_static)
target_link_options(vsl_draco PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(vsl_draco PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

vsl_layer(scene)
target_link_libraries(vsl_scene PUBLIC vsl_core PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
  vsl_draco meshoptimizer::meshoptimizer)
target_compile_definitions(vsl_scene PUBLIC VSL_ASSET_DIR="${CMAKE_SOURCE_DIR}/assets")

vsl_layer(host)
target_link_libraries(vsl_host PUBLIC vsl_scene PRIVATE embree nanoflann::nanoflann TBB::tbb)

vsl_layer(gpu)
target_link_libraries(vsl_gpu PUBLIC vsl_core Vulkan::Vulkan PRIVATE vsl_shaders)

vsl_layer(render)
target_link_libraries(vsl_render PUBLIC vsl_gpu vsl_host vsl_scene vsl_shaders PRIVATE TBB::tbb meshoptimizer::meshoptimizer)

vsl_layer(view)
# ImGui's backends are in Debian's static libimgui.a; they need GLFW and Vulkan.
target_link_libraries(vsl_view PUBLIC vsl_render vsl_host PRIVATE PkgConfig::IMGUI glfw Vulkan::Vulkan)

vsl_layer(bench)
target_link_libraries(vsl_bench PUBLIC vsl_render vsl_host PRIVATE benchmark::benchmark)
add_dependencies(vsl_bench vsl_version)

vsl_layer(app)
target_link_libraries(vsl_app PUBLIC vsl_view vsl_bench vsl_render vsl_host nlohmann_json::nlohmann_json)
add_dependencies(vsl_app vsl_version)

add_executable(vsl app/main.cpp)
target_link_libraries(vsl PRIVATE vsl_app)
# The binary sits at the top of the build tree: build/vsl.
set_target_properties(vsl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
