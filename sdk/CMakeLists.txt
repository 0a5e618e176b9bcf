# The SDK's layers, each a static library target urbanmvs::<layer> depending only on layers listed before it.
# The CLI (cli/) comes last: it is a thin shell over all of them.
foreach(layer core gpu io sim eval mvs refine fusion map export pipeline viewer cli distributed)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
