target_sources(c2g2_core PRIVATE
  atomic_file.cpp
  safetensors.cpp
)
