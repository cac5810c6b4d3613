# The Doxygen package: `make doc` builds doc/html from the public headers and the pages here;
# any doxygen warning fails the target.
find_package(Doxygen)
if(NOT DOXYGEN_FOUND)
  add_custom_target(doc COMMAND ${CMAKE_COMMAND} -E echo "doxygen not found (Debian: doxygen)" COMMAND false)
  return()
endif()
set(DS_DOC_OUTPUT ${CMAKE_BINARY_DIR}/doc)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -E make_directory ${DS_DOC_OUTPUT}
  COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "doxygen: documentation into ${DS_DOC_OUTPUT}/html (warnings are errors)"
  VERBATIM)
