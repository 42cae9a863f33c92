# GLSL compiled to SPIR-V at build time and embedded as C arrays (shaders/<name>_<stage>.h in the
# build tree), so the binary needs no shader files at run time.
find_program(SHAKER_GLSLANG glslangValidator)
shaker_require(SHAKER_GLSLANG glslang-tools "the GLSL-to-SPIR-V compiler glslangValidator")

set(_shaker_shader_sources mesh.vert mesh.frag shadow.vert floor.vert floor.frag overlay.vert
    overlay.frag ground_truth.vert ground_truth_floor.vert ground_truth.frag)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include/shaders)
set(_shaker_shader_headers)
foreach(src ${_shaker_shader_sources})
  string(REPLACE "." "_" var ${src})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/include/shaders/${var}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${SHAKER_GLSLANG} -V --target-env vulkan1.2 --quiet --vn kSpirv_${var}
            -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${CMAKE_CURRENT_SOURCE_DIR}/globals.glsl
    COMMENT "glslangValidator ${src}")
  list(APPEND _shaker_shader_headers ${out})
endforeach()
add_custom_target(shaker_shaders DEPENDS ${_shaker_shader_headers})
set(SHAKER_SHADER_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/include PARENT_SCOPE)
