# The constitutive library shared by the SPH and the FE solver (depends on Eigen only): EOS,
# hardening, return mapping, damage, programmed burn, bore loading, case-file reading.
#
# Each model registers itself from its own file (shared_materials/registry.hpp) with a static
# object that nothing else references; a linker takes such an object file from a static archive
# only when asked for the whole archive. `ringfrag_materials` is therefore an interface target
# that links the archive whole: link it, never ringfrag_materials_archive.
file(GLOB RINGFRAG_MATERIAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ringfrag_materials_archive STATIC ${RINGFRAG_MATERIAL_SOURCES})
target_link_libraries(ringfrag_materials_archive PUBLIC Eigen3::Eigen)
target_include_directories(ringfrag_materials_archive PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(ringfrag_materials_archive PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(ringfrag_materials INTERFACE)
target_link_libraries(ringfrag_materials
                      INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,ringfrag_materials_archive>")
