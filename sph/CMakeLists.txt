# The SPH solver (issue 3). Threads: OpenMP over particles.
add_subdirectory(output)

find_package(OpenMP QUIET COMPONENTS CXX)
if(NOT OpenMP_CXX_FOUND)
  message(FATAL_ERROR "RingFrag's SPH solver needs OpenMP (g++ provides it: apt-get install g++).")
endif()

# Distributed runs (sph/parallel/): MPI, and Zoltan's recursive coordinate bisection from
# Debian's Trilinos (libtrilinos-zoltan-dev) as the partitioner.
find_package(MPI QUIET COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "RingFrag's SPH solver needs MPI (apt-get install libopenmpi-dev, or run "
          "scripts/install-deps.sh).")
endif()
if(NOT TARGET ringfrag::zoltan)
  find_path(RINGFRAG_ZOLTAN_INCLUDE_DIR zoltan.h PATHS /usr/include/trilinos
            PATH_SUFFIXES trilinos)
  find_library(RINGFRAG_ZOLTAN_LIBRARY NAMES trilinos_zoltan zoltan)
  if(NOT RINGFRAG_ZOLTAN_INCLUDE_DIR OR NOT RINGFRAG_ZOLTAN_LIBRARY)
    message(FATAL_ERROR "RingFrag's distributed SPH needs Zoltan (Trilinos): zoltan.h and "
            "libtrilinos_zoltan not found.\nInstall it with: apt-get install "
            "libtrilinos-zoltan-dev\nor run scripts/install-deps.sh (or set "
            "RINGFRAG_ZOLTAN_INCLUDE_DIR and RINGFRAG_ZOLTAN_LIBRARY).")
  endif()
  add_library(ringfrag::zoltan UNKNOWN IMPORTED)
  set_target_properties(ringfrag::zoltan PROPERTIES
    IMPORTED_LOCATION ${RINGFRAG_ZOLTAN_LIBRARY}
    INTERFACE_INCLUDE_DIRECTORIES ${RINGFRAG_ZOLTAN_INCLUDE_DIR}
    INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
  message(STATUS "RingFrag: Zoltan ${RINGFRAG_ZOLTAN_LIBRARY}")
endif()

# Scenes register themselves from their own files (sph/scene_registry.hpp): `ringfrag_sph` links
# the archive whole, as shared_materials/CMakeLists.txt explains. Link it, not the archive.
add_library(ringfrag_sph_archive STATIC
  simulation.cpp
  pair_sums.cpp
  total_lagrangian.cpp
  crack_surface.cpp
  checkpoint.cpp
  kernel.cpp
  fragments.cpp
  diagnostics.cpp
  run.cpp
  outputs.cpp
  scene_outputs.cpp
  scene_registry.cpp
  thread_wait.cpp
  scenes/common.cpp
  scenes/one_dimensional.cpp
  scenes/cylinders.cpp
  scenes/ring_layout.cpp
  scenes/solid_bodies.cpp
  scenes/noh.cpp
  scenes/rubber_rings.cpp
  parallel/ranks.cpp
  parallel/checkpoint_io.cpp
  parallel/rcb_partition.cpp
  parallel/domain_decomposition.cpp
  parallel/distributed_fragments.cpp)
target_link_libraries(ringfrag_sph_archive PUBLIC ringfrag_materials ringfrag_run_support ringfrag_sph_output OpenMP::OpenMP_CXX
                                          MPI::MPI_CXX PRIVATE ringfrag::zoltan)
# sqrt need not set errno: without this the pair loops with a sqrt do not vectorise.
target_compile_options(ringfrag_sph_archive PRIVATE -fno-math-errno)
# The pair sums may reassociate their reductions (see the comment in pair_sums.cpp); only there.
# No peeling or versioning for alignment: which neighbours a SIMD lane sums must depend only on
# the particle's list, not on where the list starts in memory (that differs between MPI ranks).
set_source_files_properties(pair_sums.cpp PROPERTIES COMPILE_OPTIONS
  "-fassociative-math;-fno-signed-zeros;-fno-trapping-math;-ffinite-math-only;--param=vect-max-peeling-for-alignment=0;--param=vect-max-version-for-alignment-checks=0")
target_compile_definitions(ringfrag_sph_archive PRIVATE RINGFRAG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                RINGFRAG_PYTHON="${RINGFRAG_PYTHON}")

add_library(ringfrag_sph INTERFACE)
target_link_libraries(ringfrag_sph INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ringfrag_sph_archive>")

add_executable(ringfrag-sph ${PROJECT_SOURCE_DIR}/tools/ringfrag_sph.cpp)
target_link_libraries(ringfrag-sph PRIVATE ringfrag_sph)
