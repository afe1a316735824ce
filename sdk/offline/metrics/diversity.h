// Diversity of generated gestures: the mean L1 distance between pairs of
// feature vectors (the FGD network's features) of different generated
// samples. Two variants, which pair the samples differently:
//
//  * official_diversity — what the official evaluation code computes (reference
//    spec §9.4), so what the paper's tables report: the features stay in their
//    evaluation batches; batch b is paired row by row with batch π(b) for a
//    random permutation π of the (at most 500 first) batches. A batch that π
//    maps to itself contributes zero distances, which still count in the mean.
//  * paper_diversity — what the paper's appendix describes: 500 pairs of
//    distinct, randomly chosen sequences.
//
// Both are deterministic in their seed, drawn from std::mt19937_64 (whose
// output the C++ standard fixes) with our own index sampling. They cannot
// reproduce the official torch.randperm draws, so official_diversity matches
// the official pairing rule and distribution, not its numbers for a given torch
// seed.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace c2g2::metrics {

constexpr int64_t kOfficialDiversityMaxBatches = 500;
constexpr int64_t kPaperDiversityPairs = 500;

// The batch order of official_diversity: a uniformly random permutation of
// 0 … batches−1 (Fisher–Yates on std::mt19937_64 seeded with `seed`);
// element b is the batch paired with batch b. batches ≥ 1.
std::vector<int64_t> official_diversity_batch_order(int64_t batches, uint64_t seed);

// `features`: rows × dims row-major, the generated samples in evaluation
// order, `batch_size` per batch. Like the official DataLoader (drop_last) a
// final incomplete batch is left out, and so is every batch after the first
// 500. A single batch gives 0 (it can only be paired with itself). Errors
// (kInvalidArgument): dims or batch_size < 1, fewer rows than one batch, a
// non-finite feature.
double official_diversity(const float* features, int64_t rows, int64_t dims, int64_t batch_size, uint64_t seed);

// The sample pairs of paper_diversity: min(pairs, ⌊rows/2⌋) pairs of 2·that
// many distinct rows, drawn without replacement (partial Fisher–Yates on
// std::mt19937_64). With fewer than 2·pairs rows every pair still joins two
// different samples, but fewer pairs are averaged. rows ≥ 2, pairs ≥ 1.
std::vector<std::pair<int64_t, int64_t>> paper_diversity_pairs(int64_t rows, int64_t pairs, uint64_t seed);

// Mean over paper_diversity_pairs(rows, pairs, seed) of Σ_f |a_f − b_f|.
// Errors (kInvalidArgument): rows < 2, dims or pairs < 1, a non-finite feature.
double paper_diversity(const float* features, int64_t rows, int64_t dims, uint64_t seed,
                       int64_t pairs = kPaperDiversityPairs);

}  // namespace c2g2::metrics
