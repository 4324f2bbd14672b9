// Internal to gait/: the checks the gait reader, writer and blend share (gait.cpp).
#pragma once

#include <string>
#include <vector>

#include "hzdhlip/gait/gait.hpp"
#include "hzdhlip/util/yaml_tree.hpp"

namespace hzdhlip::gait_detail {

inline constexpr int kFormatVersion = 1;
using Reader = yaml::TreeReader;
using yaml::joinKey;
using yaml::numberText;
using NamedMatrix = std::pair<const char*, const Eigen::MatrixXd*>;
using NamedVector = std::pair<const char*, const Eigen::VectorXd*>;

// A gait in memory is consistent (names, sizes, finite values); errors name `prefix`'s keys.
void validateGait(const Gait& g, const Reader& r, const std::string& prefix);
// Throws InputError `context + ": " + what` when a and b cannot be blended.
void checkBlendable(const Gait& a, const Gait& b, const std::string& context);
// Library checks: gait models, distinct vx, blendability. `index[i]` is gait i's index in
// the file (for messages); gaits must already be sorted by vx.
void validateLibrary(const GaitLibrary& lib, const Reader& r, const std::vector<std::size_t>& index);

}  // namespace hzdhlip::gait_detail
