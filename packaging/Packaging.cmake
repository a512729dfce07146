# Installation (cmake --install) and the Debian package (cpack -G DEB): the two programs,
# the desktop entry, its icon, the manual page of topmod-cli, the sample meshes and the
# documentation, in the places a desktop application has them (packaging/README.md).
set(CMAKE_INSTALL_DOCDIR share/doc/topmod)  # Debian names the folder after the package
include(GNUInstallDirs)

install(TARGETS topmod-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET topmod)
  install(TARGETS topmod RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/topmod.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/packaging/topmod.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/128x128/apps)
endif()

# Debian's policy wants manual pages compressed.
set(TOPMOD_MAN_PAGE ${PROJECT_BINARY_DIR}/topmod-cli.1.gz)
add_custom_command(OUTPUT ${TOPMOD_MAN_PAGE}
                   COMMAND gzip -9n -c ${PROJECT_SOURCE_DIR}/packaging/topmod-cli.1 > ${TOPMOD_MAN_PAGE}
                   DEPENDS ${PROJECT_SOURCE_DIR}/packaging/topmod-cli.1 VERBATIM)
add_custom_target(topmod_man_page ALL DEPENDS ${TOPMOD_MAN_PAGE})
install(FILES ${TOPMOD_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The sample meshes users start from: the original TopMod's, and the default cube.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/topmod/ DESTINATION ${CMAKE_INSTALL_DATADIR}/topmod/samples)
install(FILES ${PROJECT_SOURCE_DIR}/assets/cube.obj ${PROJECT_SOURCE_DIR}/assets/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/topmod/samples)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_PACKAGE_NAME topmod)
set(CPACK_PACKAGE_VENDOR "TopMod")
set(CPACK_PACKAGE_CONTACT "TopMod developers <topmod@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "topological mesh modeler for high-genus manifold meshes")
set(CPACK_PACKAGE_DESCRIPTION
    "TopMod models orientable 2-manifold meshes through four topological operators on a doubly linked face list: insert and delete edges, extrude, add handles, ~35 remeshing schemes, rind, wire, columns, Sierpinski and Menger sculptures, tiled textures. Includes topmod-cli for scripts.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The libraries the programs link (FLTK, OpenGL, OSMesa, libstdc++), found by dpkg-shlibdeps.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
