#pragma once
// Shared by the campaign and the falsifier of a model (model_campaign.cpp).

#include <vector>

#include "trady/verification/model_campaign.hpp"

namespace trady::detail {

/// The input declarations of a model (its default automaton's); none when the plan adds no input.
std::vector<InputSpec> model_inputs(const Model& model, const CampaignPlan& plan);

}  // namespace trady::detail
