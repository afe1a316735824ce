target_sources(c2g2_core PRIVATE
  atomic_file.cpp
  model_pack_manifest.cpp
  safetensors.cpp
)
