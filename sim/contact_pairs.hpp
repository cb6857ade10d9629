// A scene's dynamic contact pairs made explicit, for the same physics at less cost.
//
// MuJoCo 2.2's dynamic collision (opt.collision "all") runs a broadphase at every step: body
// bounding boxes, the principal axis of their centres (an eigen-decomposition), a sweep-and-prune
// sort and a sort of the surviving pairs, a sixth of a tabletop scene's step. Which geom pairs it
// can ever pass to the narrowphase is fixed by the model (weld and parent filters, contype /
// conaffinity, excludes); the broadphase only prunes pairs whose bounding volumes are apart, which
// the narrowphase's bounding-sphere test and the geometry itself also reject. So the same contacts,
// in the same order with the same parameters, come from those pairs listed as predefined pairs
// (<contact><pair>, opt.collision "predefined") in the broadphase's order: body pair, then geom
// of the first body, then of the second. Contact parameters are mixed as MuJoCo mixes them for a
// dynamic pair (priority, solmix, max friction, margin and gap). tests/test_contact_pairs.cpp
// checks the two models step for step, bit for bit, through contact-rich motion.
#pragma once

#include <string>
#include <vector>

#include "sim/mujoco_model.hpp"

namespace tov {

/// A geom pair the dynamic collision can pass to the narrowphase: geom1 on the lower body id.
struct ContactPair {
  int geom1 = -1, geom2 = -1;
};

/// The pairs MuJoCo 2.2's dynamic collision of `m` can test, in its order (body pair signature,
/// then geom1, then geom2).
std::vector<ContactPair> dynamicContactPairs(const mjModel* m);

/// Loads an MJCF file with its dynamic contact pairs made predefined (the header's comment).
/// Returns the model as loadModel does where that would not be the same physics: a model that
/// already has predefined pairs or another collision mode, or a pair geom without a name.
/// Throws ModelError as loadModel does.
MjModelPtr loadModelWithContactPairs(const std::string& path);

}  // namespace tov
