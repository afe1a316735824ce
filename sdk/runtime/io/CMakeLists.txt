c2g2_sources(c2g2_runtime
  atomic_file.cpp
  model_pack_manifest.cpp
  safetensors.cpp
)
