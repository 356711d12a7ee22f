# Measurements, not tests: they print figures for the docs.
find_package(TBB REQUIRED)
add_executable(vsl-radius-sweep radius_sweep.cpp)
target_link_libraries(vsl-radius-sweep PRIVATE vsl_render vsl_host TBB::tbb)
set_target_properties(vsl-radius-sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_executable(vsl-render-sweep render_sweep.cpp)
target_link_libraries(vsl-render-sweep PRIVATE vsl_render vsl_host)
set_target_properties(vsl-render-sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
