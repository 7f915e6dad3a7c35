// The base domain's fidelity rounds (base_domain.h FidelityOptions) as command-line options,
// shared by encode, remesh and rd so that all three build the same domain.
#pragma once

#include <CLI/CLI.hpp>

#include "codec/encoder/base_domain/base_domain.h"

namespace semiwave::cli {

inline void add_fidelity_options(CLI::App* cmd, FidelityOptions* fidelity) {
  cmd->add_option("--fidelity-rounds", fidelity->rounds,
                  "base domain: rounds adding a site in every chart that stretches the surface "
                  "too much or holds too much of it (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-stretch", fidelity->max_stretch,
                  "base domain: charts whose L2 stretch exceeds this get a site")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-area-share", fidelity->max_area_share,
                  "base domain: charts holding more than this times the mean chart area get a site")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-added-sites", fidelity->max_added_sites,
                  "base domain: fidelity sites at most this times the first tiling's sites")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--decimation-spacing", fidelity->decimation_spacing,
                  "base domain: first sites where quadric decimation keeps vertices, at least "
                  "this many site spacings apart (0: farthest-point sampling alone)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--flip-ratio", fidelity->flip_ratio,
                  "base domain: flip a base edge whose other diagonal fits the surface with "
                  "less than this times the squared distance (0: never)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--flip-passes", fidelity->flip_passes,
                  "base domain: rounds of fits and flips per domain build")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--flip-gain", fidelity->flip_least_gain,
                  "base domain: a flip must remove at least this times the mean diamond's "
                  "squared distance")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

}  // namespace semiwave::cli
