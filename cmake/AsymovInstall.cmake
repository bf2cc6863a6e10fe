# Installation helpers: every library of services/ (and the generated IDL types) joins the export
# set `asymov-targets`, installed as the CMake package `asymov` (find_package(asymov CONFIG) gives
# asymov::core, asymov::symbolic, ...; cmake/asymovConfig.cmake.in names the dependencies).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# asymov_install_library(TARGET NAME [HEADER_DIR ...])
# Installs TARGET (exported as asymov::NAME) and the contents of each HEADER_DIR into include/.
function(asymov_install_library target name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT asymov-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          COMPONENT development)
  foreach(dir ${ARGN})
    install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development
            FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")
  endforeach()
endfunction()
