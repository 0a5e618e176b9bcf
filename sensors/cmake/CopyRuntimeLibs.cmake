# cmake -DEXECUTABLE=<file> -DDESTINATION=<dir> -P CopyRuntimeLibs.cmake
# Copies the shared libraries EXECUTABLE needs, except the C/C++ runtime that every Linux has, into DESTINATION as
# plain files named by their soname (no symlinks: some transports carry links as links only).
file(GET_RUNTIME_DEPENDENCIES
  EXECUTABLES ${EXECUTABLE}
  RESOLVED_DEPENDENCIES_VAR resolved
  UNRESOLVED_DEPENDENCIES_VAR unresolved
  POST_EXCLUDE_REGEXES
    ".*/ld-linux[^/]*$" ".*/libc\\.so[^/]*$" ".*/libm\\.so[^/]*$" ".*/libstdc\\+\\+\\.so[^/]*$"
    ".*/libgcc_s\\.so[^/]*$" ".*/libpthread\\.so[^/]*$" ".*/libdl\\.so[^/]*$" ".*/librt\\.so[^/]*$"
    ".*/libz\\.so[^/]*$")
if(unresolved)
  message(FATAL_ERROR "unresolved shared libraries of ${EXECUTABLE}: ${unresolved}")
endif()
file(MAKE_DIRECTORY ${DESTINATION})
foreach(lib ${resolved})
  get_filename_component(name ${lib} NAME)
  file(REAL_PATH ${lib} real)
  file(COPY_FILE ${real} ${DESTINATION}/${name})
  message(STATUS "runtime_libs: ${name}")
endforeach()
