// Contacts between two objects of a physics world (thesis 7.2: actors hit and are hit). Objects
// are numbered bodies first, then every actor's proxies (actor by actor, bodypart by bodypart),
// then props, then the floor; a pair is always (lower, higher), so its order is stable.
#pragma once

#include <string>
#include <vector>

#include "core/math.h"

namespace shaker::physics {

// What one substep found touching: the deepest point of the pair's manifolds.
struct Contact {
  int a = 0;  // object ids, a < b
  int b = 0;
  Vec3 point{0.0};       // world, halfway between the two surfaces
  Vec3 normal{0.0};      // unit, from b towards a (the way the contact pushes a)
  double impulse = 0.0;  // N s over the substep, summed over the pair's points
  double speed = 0.0;    // m/s, the relative speed at the point before the substep
  double depth = 0.0;    // m, how far the two interpenetrate at the point (0 when only touching)
};

enum class ContactPhase { kBegin, kPersist, kEnd };

// A pair's change, merged over one frame's substeps (contact.cc says how).
struct ContactEvent {
  double t = 0.0;  // s: the substep of the change (persist: the frame's time)
  ContactPhase phase = ContactPhase::kBegin;
  std::string a;  // object names: "ball1", "hero.R_Hand", "table", "floor"
  std::string b;
  Contact contact;
};

// One substep's touching pairs, sorted by (a, b).
struct SubstepContacts {
  double t = 0.0;
  std::vector<Contact> touching;
};

// The events of one frame: `before` is what touched at the end of the previous frame, `substeps`
// the frame's substeps in order; events are sorted by time, then pair. A pair that separates and
// touches again within the frame, touching at both ends, persists; one that touches only inside
// the frame begins and ends. `persist` adds a contact-persist at `frame_t` for pairs touching
// throughout.
std::vector<ContactEvent> merge_frame(const std::vector<Contact>& before,
                                      const std::vector<SubstepContacts>& substeps, double frame_t,
                                      bool persist, const std::vector<std::string>& names);

const char* contact_phase_name(ContactPhase phase);  // "contact-begin", ...

}  // namespace shaker::physics
