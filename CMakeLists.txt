cmake_minimum_required(VERSION 3.25)
project(RingFrag VERSION 0.1.0 LANGUAGES CXX)

# RingFrag: explosively driven steel-ring fragmentation (SPH production solver, deal.II FE
# cross-verification), sharing one constitutive library. See README.md and docs/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# A dependency that is missing stops the configuration with the Debian package that provides it.
macro(ringfrag_require package debian_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "RingFrag needs ${package}, which was not found.\n"
      "Install it with: apt-get install ${debian_package}\n"
      "or run scripts/install-deps.sh, which installs every package the project needs.")
  endif()
endmacro()

ringfrag_require(Eigen3 libeigen3-dev NO_MODULE)
ringfrag_require(Threads libc6-dev)

# Plots and reports use Debian's python3 with matplotlib, numpy and h5py (not a python that
# happens to come first on PATH, such as a pyenv one without those modules).
set(RINGFRAG_PYTHON /usr/bin/python3 CACHE FILEPATH "python3 with matplotlib, numpy, h5py")
execute_process(COMMAND ${RINGFRAG_PYTHON} -c "import matplotlib, numpy, h5py"
                RESULT_VARIABLE ringfrag_python_missing OUTPUT_QUIET ERROR_QUIET)
if(ringfrag_python_missing)
  message(FATAL_ERROR "RingFrag's plots need ${RINGFRAG_PYTHON} with matplotlib, numpy and h5py.\n"
          "Install them with: apt-get install python3-matplotlib python3-numpy python3-h5py\n"
          "or run scripts/install-deps.sh.")
endif()

add_compile_options(-Wall -Wextra)
# The particle loops vectorise with the host's SIMD width (AVX2/AVX-512 where present). Turn off
# for a binary that must run on other x86-64 machines.
option(RINGFRAG_NATIVE "Compile for the building machine's CPU (-march=native)" ON)
if(RINGFRAG_NATIVE)
  add_compile_options(-march=native)
endif()

include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(shared_materials)
add_subdirectory(run_support)
add_subdirectory(tools)
add_subdirectory(sph)

# The FE cross-verification model (fem/) needs deal.II 9.4 with MPI, p4est and Trilinos.
option(RINGFRAG_WITH_FEM "Build the deal.II FE model" ON)
if(RINGFRAG_WITH_FEM)
  ringfrag_require(deal.II libdeal.ii-dev 9.4 HINTS /usr/share/cmake/deal.II)
  message(STATUS "RingFrag: deal.II ${DEAL_II_PACKAGE_VERSION} found (MPI: ${DEAL_II_WITH_MPI})")
  if(EXISTS ${CMAKE_SOURCE_DIR}/fem/CMakeLists.txt)
    add_subdirectory(fem)
  endif()
endif()

option(RINGFRAG_BUILD_TESTS "Build the GoogleTest suite" ON)
if(RINGFRAG_BUILD_TESTS)
  ringfrag_require(GTest libgtest-dev)
  enable_testing()
  add_subdirectory(tests)
endif()

option(RINGFRAG_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
if(RINGFRAG_BUILD_BENCHMARKS)
  ringfrag_require(benchmark libbenchmark-dev)
  add_subdirectory(bench)
endif()
