# Styles are data (architecture.md): nothing here is compiled. Tests validate every .style file.
file(GLOB_RECURSE SHAKER_STYLE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.style)
set(SHAKER_STYLE_FILES ${SHAKER_STYLE_FILES} PARENT_SCOPE)
