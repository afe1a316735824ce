add_subdirectory(c2g2)
add_subdirectory(soak)
