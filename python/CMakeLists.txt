# The Python package dtec (docs/python.md): build/python/dtec/ holds the
# pure-Python part (copied from python/dtec/), the compiled _dtec module, the
# packaged configs/paper.toml and the service's gRPC stubs (dtec/v1/), so that
# `PYTHONPATH=build/python /usr/bin/python3 -c "import dtec"` works; `pip
# install .` (pyproject.toml, setup.py) builds the target dtec_python and
# installs that directory.
#
# The interpreter: Debian's /usr/bin/python3 (where python3-numpy and
# python3-torch are installed) unless -DPython_EXECUTABLE=... says otherwise;
# a python3 first on PATH (pyenv, a venv) may lack NumPy.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(dtec_py_dir ${PROJECT_BINARY_DIR}/python/dtec)
# NO_EXTRAS: no LTO pass (it only slows the link; the libraries are not LTO objects).
file(GLOB dtec_py_module_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_dtec NO_EXTRAS ${dtec_py_module_srcs})
target_link_libraries(_dtec PRIVATE dtec_experiment dtec_options)
set_target_properties(_dtec PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${dtec_py_dir})

# The pure-Python files (python/dtec/ and its subpackages), copied at every
# build (so edits reach build/python).
file(GLOB_RECURSE dtec_py_srcs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/dtec CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/dtec/*.py)
set(dtec_py_copies)
foreach(n ${dtec_py_srcs})
  add_custom_command(OUTPUT ${dtec_py_dir}/${n}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/dtec/${n} ${dtec_py_dir}/${n}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dtec/${n} VERBATIM)
  list(APPEND dtec_py_copies ${dtec_py_dir}/${n})
endforeach()
# The service's protocol for dtec.client: proto/dtec/v1/edge.proto compiled
# at build time by Debian's protoc and its gRPC Python plugin
# (protobuf-compiler-grpc) into dtec/v1/edge_pb2.py and edge_pb2_grpc.py.
# The output root is build/python, so that the generated
# `from dtec.v1 import edge_pb2` finds the stubs inside the package
# (python/dtec/v1/__init__.py makes dtec.v1 a package). They import the
# runtime of python3-protobuf and python3-grpcio, matched to this protoc.
find_program(DTEC_GRPC_PYTHON_PLUGIN grpc_python_plugin REQUIRED)
set(dtec_py_stubs ${dtec_py_dir}/v1/edge_pb2.py ${dtec_py_dir}/v1/edge_pb2_grpc.py)
add_custom_command(
  OUTPUT ${dtec_py_stubs}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${dtec_py_dir}/v1
  COMMAND protobuf::protoc --proto_path=${PROJECT_SOURCE_DIR}/proto
          --python_out=${PROJECT_BINARY_DIR}/python --grpc_out=${PROJECT_BINARY_DIR}/python
          --plugin=protoc-gen-grpc=${DTEC_GRPC_PYTHON_PLUGIN}
          ${PROJECT_SOURCE_DIR}/proto/dtec/v1/edge.proto
  DEPENDS ${PROJECT_SOURCE_DIR}/proto/dtec/v1/edge.proto
  COMMENT "protoc dtec/v1/edge.proto (Python)"
  VERBATIM)
list(APPEND dtec_py_copies ${dtec_py_stubs})
# The paper's configuration, the default of dtec.Env, VectorEnv and run
# (dtec.DEFAULT_CONFIG): packaged next to __init__.py, so that the default
# never depends on the current directory (configs/paper.toml includes no
# other file).
add_custom_command(OUTPUT ${dtec_py_dir}/configs/paper.toml
                   COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/configs/paper.toml
                           ${dtec_py_dir}/configs/paper.toml
                   DEPENDS ${PROJECT_SOURCE_DIR}/configs/paper.toml VERBATIM)
list(APPEND dtec_py_copies ${dtec_py_dir}/configs/paper.toml)
# Everything the package holds is built into ${dtec_py_dir} by this target;
# `pip install .` (setup.py) builds it and installs that directory whole,
# so a file generated into it here is installed too.
add_custom_target(dtec_python ALL DEPENDS ${dtec_py_copies} _dtec)

# The C++ side of the bit-equality tests: scripted actions through DtecEnv
# and through the run loop (python/tests/test_equality.py runs it).
add_executable(dtec-python-reference ${CMAKE_CURRENT_SOURCE_DIR}/tests/reference.cpp)
target_link_libraries(dtec-python-reference PRIVATE dtec_experiment)
set_target_properties(dtec-python-reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# pytest through ctest, from the repository root (the tests read configs/).
add_test(NAME python-pytest
         COMMAND ${Python_EXECUTABLE} -m pytest python/tests -q -p no:cacheprovider
                 --ignore=python/tests/test_pip_install.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python-pytest PROPERTIES
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DTEC_BINARY=$<TARGET_FILE:dtec>;DTEC_PYTHON_REFERENCE=$<TARGET_FILE:dtec-python-reference>;OMP_NUM_THREADS=1"
  TIMEOUT 300)

# `pip install --no-build-isolation --no-index .` into a fresh venv, then
# dtec from outside the repository (python/tests/test_pip_install.py). Its
# own CMake build of the package is kept in pip-test/ (a rerun rebuilds
# nothing); the first one takes minutes without ccache, hence the timeout.
add_test(NAME python-pip-install
         COMMAND ${Python_EXECUTABLE} -m pytest python/tests/test_pip_install.py -q -p no:cacheprovider
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python-pip-install PROPERTIES
  ENVIRONMENT "DTEC_PIP_TEST_BUILD_DIR=${PROJECT_BINARY_DIR}/pip-test"
  PROCESSORS 2 TIMEOUT 1800)
