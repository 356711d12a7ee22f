# Writes the git revision into a header at every build (only touched when it
# changes), so EXR metadata names the code that made the image.
set(VSL_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/vsl_version.h)
add_custom_target(vsl_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${VSL_VERSION_HEADER}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${VSL_VERSION_HEADER}
  COMMENT "git revision")
