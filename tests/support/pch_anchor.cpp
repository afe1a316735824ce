// Owner of the precompiled torch/gtest header that torch-using tests reuse.
TEST(PchAnchor, TorchHeaderCompiles) { EXPECT_EQ(torch::ones({2}).sum().item<float>(), 2.0f); }
