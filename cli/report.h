#pragma once
// The metric's figures as JSON and as text: one definition shared by every command that reports
// a score, so every report prints the same keys computed by vamir::score.
#include <nlohmann/json.hpp>
#include <ostream>

#include "vamir/api/reconstruct.h"
#include "vamir/metric/score.h"
#include "vamir/problem.h"
#include "vamir/truth/interface_distance.h"

namespace vamir::cli {

/// Keys: e_mixed, e_max, e_all, partition_defect, open_edges, crack_measure, mixed_cells, faces,
/// vertices, materials (list of {name, reconstructed_volume, given_volume}).
nlohmann::json score_json(const Problem& problem, const Score& score);

void print_score(std::ostream& out, const Problem& problem, const Score& score);

/// The Seed's statistics: subdivisions, mixed, marching and discrete cells, Potts sweeps.
nlohmann::json seed_statistics_json(int subdivisions, const SeedStatistics& statistics);

/// The figures of a score against the cleaned fractions: e_mixed, e_max, e_all, mixed_cells.
nlohmann::json cleaned_score_json(const Score& score);

/// What the noise floor set aside: noise_floor, cleaned_cells, mixed_made_pure,
/// largest_set_aside, set_aside (list of {name, volume}).
nlohmann::json noise_floor_json(const Problem& problem, const NoiseFloorReport& report);

/// `vamir reconstruct`'s report: score_json's keys (against the fractions as given), strategy,
/// iterations, mean normal angles of the output and the seed mesh, seed (seed_statistics_json),
/// cleaned (cleaned_score_json: against the fractions without the haze), noise_floor
/// (noise_floor_json), parameters, seconds per stage.
nlohmann::json reconstruct_json(const Problem& problem, const ReconstructResult& result);

/// The distance to the truth (the `truth` section of every report): cell_width, spacing,
/// samples_per_cell, unmatched_reconstructed_area, unmatched_true_area, all and pairs (list);
/// each pair: materials (names), reconstructed_area, true_area, matched, samples, and to_truth,
/// from_truth, two_sided, each {mean, p95, max} in world units and {mean,p95,max}_cells in cell
/// widths.
nlohmann::json distance_json(const Problem& problem, const InterfaceDistance& distance,
                             const DistanceOptions& options);

void print_distance(std::ostream& out, const Problem& problem, const InterfaceDistance& distance);

}  // namespace vamir::cli
