target_sources(c2g2_engine PRIVATE model_evaluation.cpp)
