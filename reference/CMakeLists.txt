# reference/: the scene model (shared by every backend), the lecture's formulas at any
# precision, and the reference renderer built on them.
add_subdirectory(model)
add_subdirectory(formulas)
add_subdirectory(render)
