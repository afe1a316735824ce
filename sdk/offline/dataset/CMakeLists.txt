# Training-clip datasets: sampling takes into clips, the dataset files.
c2g2_sources(c2g2_offline
  clip_dataset.cpp
  clip_dataset_writer.cpp
  clip_sampler.cpp
  dataset_builder.cpp
  mean_dir_vec.cpp
)
