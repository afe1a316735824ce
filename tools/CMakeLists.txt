add_subdirectory(c2g2)
