cmake_minimum_required(VERSION 3.25)
project(dtec VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DTEC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DTEC_WERROR "Treat warnings as errors" OFF)
option(DTEC_FUZZ "Build the libFuzzer targets of fuzz/ (clang; implies DTEC_SANITIZE)" OFF)
if(DTEC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DTEC_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(DTEC_SANITIZE ON)
endif()
# The Python module (python/, docs/python.md). Off under the sanitizers: an
# ASan-built extension cannot be loaded into an un-sanitized interpreter.
option(DTEC_BUILD_PYTHON "Build the pybind11 module dtec into build/python" ON)
if(DTEC_SANITIZE AND DTEC_BUILD_PYTHON)
  message(STATUS "dtec: DTEC_BUILD_PYTHON off under DTEC_SANITIZE / DTEC_FUZZ")
  set(DTEC_BUILD_PYTHON OFF)
endif()
if(DTEC_BUILD_PYTHON)
  # The static libraries are linked into a shared extension module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# The network update is GEMM-bound: the wider the vectors, the faster. Its
# products run our own kernels (src/nn/gemm_avx512.cpp, gemm_avx2.cpp),
# which are compiled for their own target whatever DTEC_ARCH says (below:
# per-file -march) and chosen at start-up from cpuid (src/nn/kernel_select.cpp;
# DTEC_KERNELS=avx512|avx2|generic forces one), so DTEC_ARCH is what the rest
# of the code is compiled for:
#  - portable (the default): x86-64-v3 (AVX2 + FMA), i.e. one binary for
#    every AVX2 CPU, that still runs the AVX-512 kernels where the CPU has
#    them. What a cluster needs: a binary built on an AVX-512 login node runs
#    on AVX2 compute nodes (docs/cluster.md), and every AVX2 and AVX-512
#    machine computes the same bits (the two kernel sets agree bitwise).
#  - auto: the highest x86-64 level the building CPU runs (x86-64-v4 =
#    AVX-512, else x86-64-v3). On an AVX-512 machine the rest of the code is
#    then vectorised at 512 bits (docs/performance.md has what that buys),
#    and the binary runs only on AVX-512 CPUs.
#  - none: the x86-64 baseline for the rest (the kernels still dispatched):
#    for CPUs without AVX2.
#  - anything else: a -march value.
# A binary started on a CPU that lacks what its DTEC_ARCH needs stops at load
# time with exit code 2 and a message (src/util/cpu_guard.cpp), not SIGILL.
# Results are deterministic for a seed within one build and kernel path; the
# AVX-512 and AVX2 kernels give the same bits, but the rest of the code
# (Eigen's vectorised element-wise passes and reductions) rounds differently
# for different levels.
set(DTEC_ARCH "portable" CACHE STRING "portable | auto | none | a -march value")
if(DTEC_ARCH STREQUAL "portable")
  set(dtec_march "x86-64-v3")
elseif(DTEC_ARCH STREQUAL "auto")
  # The probe reads the load-time check's list of features and levels.
  try_run(dtec_level dtec_level_compiled ${PROJECT_BINARY_DIR}/cpu-check
          SOURCES ${PROJECT_SOURCE_DIR}/cmake/cpu_x86_level.cpp
          CMAKE_FLAGS "-DINCLUDE_DIRECTORIES=${PROJECT_SOURCE_DIR}/include"
          CXX_STANDARD 20)
  if(dtec_level_compiled AND dtec_level EQUAL 4)
    set(dtec_march "x86-64-v4")
  elseif(dtec_level_compiled AND dtec_level EQUAL 3)
    set(dtec_march "x86-64-v3")
  endif()
elseif(NOT DTEC_ARCH STREQUAL "none")
  set(dtec_march "${DTEC_ARCH}")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)  # headers only: Boost.Math (model::NoncentralFading)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # serve's status endpoints

add_library(dtec_options INTERFACE)
target_compile_options(dtec_options INTERFACE -Wall -Wextra -Wpedantic)
# Eigen aligns its heap arrays to the widest vector the TU is compiled for:
# 32 bytes in an x86-64-v3 build, where the AVX-512 kernels' 64-byte loads of
# weights and Adam moments would then straddle two cache lines (Adam 33%
# slower, the update 7%). Cache-line alignment in every build and TU (it is
# part of Eigen's ABI, so it must be the same everywhere).
target_compile_definitions(dtec_options INTERFACE EIGEN_MAX_ALIGN_BYTES=64)
if(DTEC_WERROR)
  target_compile_options(dtec_options INTERFACE -Werror)
endif()
if(dtec_march)
  message(STATUS "dtec: -march=${dtec_march}")
  target_compile_options(dtec_options INTERFACE -march=${dtec_march})
  # GCC 12's AVX-512 intrinsics initialise their "undefined" vectors from
  # themselves (__m512 __Y = __Y), which -Wmaybe-uninitialized reports
  # wherever Eigen inlines them (GCC bug 105593, fixed in GCC 13).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13
     AND dtec_march MATCHES "v4|native|avx512|sapphirerapids|icelake|skylake-avx512|cascadelake|tigerlake|znver4")
    target_compile_options(dtec_options INTERFACE -Wno-maybe-uninitialized)
    if(DTEC_SANITIZE)  # the same bug, reported as definite under the sanitizers
      target_compile_options(dtec_options INTERFACE -Wno-uninitialized)
    endif()
  endif()
endif()
if(DTEC_SANITIZE)
  target_compile_options(dtec_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(dtec_options INTERFACE -fsanitize=address,undefined)
endif()
if(DTEC_FUZZ)
  # Coverage instrumentation for libFuzzer in every library; only the fuzz
  # targets link libFuzzer itself (fuzz/CMakeLists.txt).
  target_compile_options(dtec_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

# One static library per concept. The DEPS lists are the architecture:
# dependencies point one way (model knows nothing of RL, nn nothing of the
# paper, replay nothing of networks).
function(dtec_module name)
  cmake_parse_arguments(M "" "" "DEPS;EXTERNAL" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  if(srcs)
    set(scope PUBLIC)
    add_library(dtec_${name} STATIC ${srcs})
  else()  # a module that is only headers so far
    set(scope INTERFACE)
    add_library(dtec_${name} INTERFACE)
  endif()
  target_include_directories(dtec_${name} ${scope} ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(dtec_${name} ${scope} dtec_options ${M_EXTERNAL})
  foreach(d ${M_DEPS})
    target_link_libraries(dtec_${name} ${scope} dtec_${d})
  endforeach()
endfunction()

dtec_module(util     EXTERNAL fmt::fmt nlohmann_json::nlohmann_json)
# Provenance that runs record (include/dtec/util/build_info.hpp): generated
# at every build, since the commit changes without a reconfigure.
string(TOUPPER "${CMAKE_BUILD_TYPE}" dtec_build_type)
set(dtec_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${dtec_build_type}}")
if(dtec_march)
  string(APPEND dtec_flags " -march=${dtec_march}")
endif()
if(DTEC_SANITIZE)
  string(APPEND dtec_flags " -fsanitize=address,undefined")
endif()
string(STRIP "${dtec_flags}" dtec_flags)
set(dtec_build_info_cpp ${PROJECT_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(dtec_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${dtec_build_info_cpp}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          "-DFLAGS=${dtec_flags}" -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${dtec_build_info_cpp}
  COMMENT "build provenance"
  VERBATIM)
target_sources(dtec_util PRIVATE ${dtec_build_info_cpp})
add_dependencies(dtec_util dtec_build_info)
# The load-time CPU check (include/dtec/util/cpu_guard.hpp): compiled for the
# x86-64 baseline so that it runs on any CPU and says what is missing, where
# the rest of the build would die with SIGILL. --undefined takes its object
# from the static library into every executable and the Python module.
if(dtec_march)
  set(dtec_guard_march "${dtec_march}")
else()
  set(dtec_guard_march "the compiler's default")
endif()
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/util/cpu_guard.cpp PROPERTIES
  COMPILE_DEFINITIONS "DTEC_BUILT_ARCH=\"${DTEC_ARCH}\";DTEC_BUILT_MARCH=\"${dtec_guard_march}\"")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/util/cpu_guard.cpp PROPERTIES
    COMPILE_OPTIONS "-march=x86-64;-mtune=generic")
endif()
target_link_options(dtec_util INTERFACE "LINKER:--undefined=dtec_cpu_guard_linked")
dtec_module(config   DEPS util EXTERNAL PkgConfig::TOMLPP)
dtec_module(model    DEPS util config EXTERNAL Boost::headers)
dtec_module(gaze     DEPS util config)
dtec_module(world    DEPS util config model gaze)
dtec_module(twin     DEPS util config model world)
dtec_module(env      DEPS util config model world twin policy)
# policy (below) is the interface env implements: DecisionContext, Environment, WorldTruth.
dtec_module(nn       DEPS util EXTERNAL Eigen3::Eigen)
# The product kernels, one translation unit per target, each compiled for its
# own instruction set (after the build's -march, so it wins) and run only
# where cpuid says the CPU has it. Nothing inline is shared between them and
# the rest (src/nn/gemm_kernels.hpp), so the linker cannot hand the rest an
# AVX-512 copy of a function.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(dtec_avx512_flags -march=x86-64-v4)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC bug 105593 (see above), in the AVX-512 intrinsics.
    list(APPEND dtec_avx512_flags -Wno-maybe-uninitialized -Wno-uninitialized)
  endif()
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/nn/gemm_avx512.cpp
                              PROPERTIES COMPILE_OPTIONS "${dtec_avx512_flags}")
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/nn/gemm_avx2.cpp
                              PROPERTIES COMPILE_OPTIONS "-march=x86-64-v3")
  target_compile_definitions(dtec_nn PRIVATE DTEC_NN_KERNELS_AVX512 DTEC_NN_KERNELS_AVX2)
endif()
dtec_module(replay   DEPS util)
# The interface of every controller and its registry row (the table itself
# is registry's): below the baselines, the oracle and the learners.
dtec_module(policy   DEPS util config model gaze world twin replay)
dtec_module(baseline DEPS util config model env policy)
# baseline: the oracle's header still names the interface baseline::Policy.
dtec_module(oracle   DEPS util config model env policy baseline)
dtec_module(agent    DEPS util config nn replay)
# The learners: a DDPG agent on the DTEC environment (action mapping, reward
# labels); the only module that knows both the agent and the paper.
dtec_module(learner  DEPS util config model env policy oracle agent)
# The policy registry: a table of rows, a value the run, the reproduction and
# the front ends are handed; its built-in rows name every controller.
dtec_module(registry DEPS util config policy baseline oracle learner)
dtec_module(experiment DEPS util config env policy baseline oracle agent learner registry
                       EXTERNAL nlohmann_json::nlohmann_json)
dtec_module(reproduce DEPS util config model world policy registry experiment
                     EXTERNAL nlohmann_json::nlohmann_json PkgConfig::TOMLPP spdlog::spdlog)
target_compile_definitions(dtec_reproduce PRIVATE DTEC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dtec_module(cli      DEPS util config model gaze env policy baseline registry experiment reproduce
                     EXTERNAL nlohmann_json::nlohmann_json CLI11::CLI11 spdlog::spdlog)
# The network service `dtec serve` (docs/serve.md): the top of the graph,
# so nothing else may depend on it; its metrics and health endpoints are
# served over HTTP on a side port (cpp-httplib).
# Its protocol (proto/dtec/v1/*.proto) is compiled at build time by
# Debian's protoc and grpc_cpp_plugin into a library of its own, built
# without the project's warnings (the generated code is not ours).
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_program(DTEC_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
set(dtec_proto_out ${PROJECT_BINARY_DIR}/generated/proto)
set(dtec_protos dtec/v1/edge)
set(dtec_proto_srcs)
foreach(p ${dtec_protos})
  list(APPEND dtec_proto_srcs ${dtec_proto_out}/${p}.pb.cc ${dtec_proto_out}/${p}.grpc.pb.cc)
  add_custom_command(
    OUTPUT ${dtec_proto_out}/${p}.pb.cc ${dtec_proto_out}/${p}.pb.h
           ${dtec_proto_out}/${p}.grpc.pb.cc ${dtec_proto_out}/${p}.grpc.pb.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dtec_proto_out}
    COMMAND protobuf::protoc --proto_path=${PROJECT_SOURCE_DIR}/proto --cpp_out=${dtec_proto_out}
            --grpc_out=${dtec_proto_out} --plugin=protoc-gen-grpc=${DTEC_GRPC_CPP_PLUGIN}
            ${PROJECT_SOURCE_DIR}/proto/${p}.proto
    DEPENDS ${PROJECT_SOURCE_DIR}/proto/${p}.proto
    COMMENT "protoc ${p}.proto"
    VERBATIM)
endforeach()
add_library(dtec_proto STATIC ${dtec_proto_srcs})
target_include_directories(dtec_proto SYSTEM PUBLIC ${dtec_proto_out})
target_link_libraries(dtec_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
if(DTEC_SANITIZE)
  target_compile_options(dtec_proto PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
endif()
if(DTEC_FUZZ)
  target_compile_options(dtec_proto PRIVATE -fsanitize=fuzzer-no-link)
endif()
dtec_module(serve    DEPS util config model gaze world twin env policy registry experiment
                     EXTERNAL dtec_proto PkgConfig::HTTPLIB spdlog::spdlog fmt::fmt CLI11::CLI11)
# The serve tests' client of grpc.health.v1: Debian's libgrpc++ serves the
# health service but ships neither its .proto nor C++ stubs of it, so the
# tests compile their own copy of its messages (tests/serve/health.proto).
set(dtec_test_proto_out ${PROJECT_BINARY_DIR}/generated/test-proto)
add_custom_command(
  OUTPUT ${dtec_test_proto_out}/health.pb.cc ${dtec_test_proto_out}/health.pb.h
         ${dtec_test_proto_out}/health.grpc.pb.cc ${dtec_test_proto_out}/health.grpc.pb.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${dtec_test_proto_out}
  COMMAND protobuf::protoc --proto_path=${PROJECT_SOURCE_DIR}/tests/serve
          --cpp_out=${dtec_test_proto_out} --grpc_out=${dtec_test_proto_out}
          --plugin=protoc-gen-grpc=${DTEC_GRPC_CPP_PLUGIN}
          ${PROJECT_SOURCE_DIR}/tests/serve/health.proto
  DEPENDS ${PROJECT_SOURCE_DIR}/tests/serve/health.proto
  COMMENT "protoc tests/serve/health.proto"
  VERBATIM)
add_library(dtec_test_health_proto STATIC EXCLUDE_FROM_ALL
            ${dtec_test_proto_out}/health.pb.cc ${dtec_test_proto_out}/health.grpc.pb.cc)
target_include_directories(dtec_test_health_proto SYSTEM PUBLIC ${dtec_test_proto_out})
target_link_libraries(dtec_test_health_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
if(DTEC_SANITIZE)
  target_compile_options(dtec_test_health_proto PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
endif()

add_executable(dtec apps/dtec_main.cpp)
target_link_libraries(dtec PRIVATE dtec_cli dtec_serve)
set_target_properties(dtec PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The channel-trace generator dtec-channel-ns3 (docs/channel-traces.md),
# which `dtec channel generate` runs from next to the dtec binary: the only
# target that includes ns-3's headers or links ns-3 (Debian's libns3-dev).
# Its ns-3 translation unit is C++17: ns-3.37's headers are not all C++20.
find_package(ns3 REQUIRED)
add_library(dtec_ns3_link OBJECT apps/channel-ns3/ns3_link.cpp)
set_target_properties(dtec_ns3_link PROPERTIES CXX_STANDARD 17)
target_compile_options(dtec_ns3_link PRIVATE -Wall -Wextra -Wpedantic)
set(dtec_ns3_libs ns3::libspectrum ns3::libpropagation ns3::libmobility ns3::libantenna
                  ns3::libnetwork ns3::libcore)
target_link_libraries(dtec_ns3_link PRIVATE ${dtec_ns3_libs})
add_executable(dtec-channel-ns3 apps/channel-ns3/main.cpp $<TARGET_OBJECTS:dtec_ns3_link>)
target_link_libraries(dtec-channel-ns3 PRIVATE dtec_world dtec_config CLI11::CLI11 fmt::fmt
                                               ${dtec_ns3_libs})
set_target_properties(dtec-channel-ns3 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_dependencies(dtec dtec-channel-ns3)

# The channel traces of configs/scenarios/indoor-3gpp.toml, seeds 1-5: the
# paper's 4 users, InH-OfficeOpen at 3.5 GHz, 25000 slots (250 rounds of 100),
# and the same channels at 100000 slots (1000 rounds) for the 1000-round
# protocol of profile scenarios-long. A trace's gains are normalised over the
# whole trace, so the long ones are not the short ones extended: both exist,
# and the committed 240-round results keep their traces.
set(dtec_indoor_config ${PROJECT_SOURCE_DIR}/configs/scenarios/indoor-3gpp.toml)
set(dtec_indoor_traces)
set(dtec_indoor_commands)
foreach(seed 1 2 3 4 5)
  foreach(length "" "-long")
    if(length STREQUAL "")
      set(slots 25000)
    else()
      set(slots 100000)
    endif()
    set(trace ${PROJECT_BINARY_DIR}/traces/indoor-3gpp${length}-seed${seed}.dtct)
    list(APPEND dtec_indoor_traces ${trace})
    list(APPEND dtec_indoor_commands COMMAND $<TARGET_FILE:dtec-channel-ns3> --scenario InH-OfficeOpen
         --config ${dtec_indoor_config} --slots ${slots} --seed ${seed} --out ${trace})
  endforeach()
endforeach()
add_custom_command(OUTPUT ${dtec_indoor_traces}
  ${dtec_indoor_commands}
  DEPENDS dtec-channel-ns3 ${dtec_indoor_config}
  COMMENT "channel traces of configs/scenarios/indoor-3gpp.toml (ns-3, seeds 1-5)"
  VERBATIM)
add_custom_target(dtec_indoor_traces ALL DEPENDS ${dtec_indoor_traces})

# Tests mirror the source tree: tests/<module>/*.cpp -> one binary per module.
enable_testing()
include(GoogleTest)
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(mod ${dir} NAME)
    file(GLOB tsrcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(tsrcs)
      add_executable(dtec-test-${mod} ${tsrcs})
      # A module's tests link that module only (so they build alone); the
      # cli tests run the dtec binary.
      if(TARGET dtec_${mod})
        set(under_test dtec_${mod})
      else()
        set(under_test dtec_cli)
      endif()
      target_link_libraries(dtec-test-${mod} PRIVATE ${under_test} GTest::gtest GTest::gtest_main GTest::gmock)
      target_compile_definitions(dtec-test-${mod} PRIVATE
        DTEC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DTEC_BINARY="$<TARGET_FILE:dtec>")
      if(mod STREQUAL "cli")
        add_dependencies(dtec-test-${mod} dtec)
      endif()
      if(mod STREQUAL "serve")
        target_link_libraries(dtec-test-${mod} PRIVATE dtec_test_health_proto)
      endif()
      # The service's tests carry its name (serve.Suite.Test), so that those
      # who work on it run them alone with `ctest -R serve`.
      set(prefix_args)
      if(mod STREQUAL "serve")
        set(prefix_args TEST_PREFIX serve.)
      endif()
      gtest_discover_tests(dtec-test-${mod} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                           ${prefix_args})
    endif()
  endif()
endforeach()

if(DTEC_FUZZ)
  add_subdirectory(fuzz)
endif()

if(DTEC_BUILD_PYTHON)
  add_subdirectory(python)
endif()

file(GLOB bench_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
# bench/serve_load*.cpp: the load generator of `dtec serve`, a program of its
# own (docs/performance.md, "Serving"); it drives sessions through the
# service's private client header (src/serve).
set(serve_load_srcs ${bench_srcs})
list(FILTER serve_load_srcs INCLUDE REGEX "/serve_load[^/]*\\.cpp$")
list(FILTER bench_srcs EXCLUDE REGEX "/serve_load[^/]*\\.cpp$")
if(serve_load_srcs)
  add_executable(dtec-serve-load ${serve_load_srcs})
  target_link_libraries(dtec-serve-load PRIVATE dtec_cli dtec_serve)
  target_include_directories(dtec-serve-load PRIVATE ${PROJECT_SOURCE_DIR}/src/serve)
  set_target_properties(dtec-serve-load PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
if(bench_srcs)
  add_executable(dtec-bench ${bench_srcs})
  target_link_libraries(dtec-bench PRIVATE dtec_cli dtec_serve dtec_nn dtec_replay benchmark::benchmark)
  set_target_properties(dtec-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
