# Compiles GLSL to SPIR-V at build time with glslang and embeds each module as
# a C array header (glslangValidator --vn). A shader error fails the build;
# include dependencies are tracked through glslang's depfile.
function(vsl_compile_shaders target)
  set(out_dir ${CMAKE_BINARY_DIR}/generated/shaders)
  file(MAKE_DIRECTORY ${out_dir})
  set(headers)
  foreach(src ${ARGN})
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" var ${name})
    set(out ${out_dir}/${name}.h)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 -g0
              -I${CMAKE_SOURCE_DIR}/shaders --vn spv_${var}
              --depfile ${out}.d -o ${out} ${abs}
      DEPENDS ${abs}
      DEPFILE ${out}.d
      COMMENT "glslang ${name}"
      VERBATIM)
    list(APPEND headers ${out})
  endforeach()
  add_custom_target(${target}_spv DEPENDS ${headers})
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE ${CMAKE_BINARY_DIR}/generated)
  add_dependencies(${target} ${target}_spv)
endfunction()
