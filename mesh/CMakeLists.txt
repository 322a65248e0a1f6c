# The explicit strategy beside the interface mesh it moves, and the analysis of output meshes
# (docs/ARCHITECTURE.md, "Folders").
add_subdirectory(vamir/mesh)
add_subdirectory(vamir/analysis)
