// Key goals (docs/style-format.md, "Goals"): a style key may place a handle (`goal L_Hand.palm
// X Y Z`) or aim one (`goal Head.eyes aim X Y Z`) instead of giving joint angles. This turns
// them into joint values once, when the style loads. Per base motion, key by key in time order,
// one solve (ik::Solver) over the bodyparts on the goals' chains (style_validator.h's
// key_goal_chain) that the key does not give, starting from — and by 4.4.1's minimal deviation
// staying closest to — the previous key's pose as resolved (the rest pose before the first key)
// with this key's values applied. The root and the legs are never on a chain, so the feet stay
// planted. It lives in ik because the style module may not depend on the solver.
#pragma once

#include "skeleton/character_model.h"
#include "style/style.h"
#include "style/style_locations.h"

namespace shaker::ik {

inline constexpr double kKeyGoalPositionTolerance = 1e-3;        // metres
inline constexpr double kKeyGoalAimTolerance = 0.1 * kDegToRad;  // radians

// A copy of `style` in which every key's goals have become joint values: each bodypart a key's
// goals move is appended to its joints (in the model's order; the key's own values stay as they
// are, bit for bit), and no goal is left. Keys without goals and sampled base motions are
// copied unchanged. Throws shaker::Error for an invalid style (validate_style's first finding)
// and for a goal the free joints cannot meet within the tolerances above, stating the
// residual — at the goal line's file:line:column when `where`, the parser's locations of
// `style`, is given. Deterministic: the same style gives the same bits.
Style resolve_key_goals(const Style& style, const CharacterModel& model,
                        const StyleLocations* where = nullptr);

}  // namespace shaker::ik
