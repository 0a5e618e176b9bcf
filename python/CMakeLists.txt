# The Python module `urbanmvs` (pybind11): datasets as numpy arrays, PatchMatch on chosen frames, seeds from
# numpy, the Reconstructor with Python callbacks, maps and the KITTI metrics. Built when pybind11 and Python's
# development files are found (Debian: pybind11-dev, python3-dev; at run time python3-numpy); its tests
# (python3-pytest) run from ctest.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter: the one python3-numpy and python3-pytest install into.
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
if(URBANMVS_STATIC_DEPS)
  message(STATUS "UrbanMVS: Python module OFF (URBANMVS_STATIC_DEPS: Debian's static archives are not "
    "position-independent)")
  return()
endif()
find_package(Python COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "UrbanMVS: Python module OFF (needs pybind11-dev and python3-dev)")
  return()
endif()

# NO_EXTRAS: no link-time optimization over the SDK's archives (minutes on CI's two cores) and no strip.
pybind11_add_module(urbanmvs_python MODULE NO_EXTRAS
  src/module.cc src/config.cc src/bind_dataset.cc src/bind_depth.cc src/bind_pipeline.cc src/bind_map.cc
  src/bind_eval.cc)
set_target_properties(urbanmvs_python PROPERTIES OUTPUT_NAME urbanmvs
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(urbanmvs_python PRIVATE urbanmvs::pipeline urbanmvs::eval urbanmvs::sim
  urbanmvs::sensors urbanmvs::studies urbanmvs::map urbanmvs::io urbanmvs::refine urbanmvs::mvs)
urbanmvs_set_warnings(urbanmvs_python)
message(STATUS "UrbanMVS: Python module ON (${Python_EXECUTABLE}, pybind11 ${pybind11_VERSION})")

if(URBANMVS_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy, pytest"
    RESULT_VARIABLE python_test_deps OUTPUT_QUIET ERROR_QUIET)
  if(python_test_deps EQUAL 0)
    add_test(NAME python_test
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python_test PROPERTIES TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;URBANMVS_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  else()
    message(STATUS "UrbanMVS: Python tests OFF (${Python_EXECUTABLE} lacks numpy or pytest)")
  endif()
endif()

# Debian's layout: with --prefix /usr (or PYTHONPATH=<prefix>/lib/python3/dist-packages) `import urbanmvs` works.
install(TARGETS urbanmvs_python LIBRARY DESTINATION lib/python3/dist-packages)
