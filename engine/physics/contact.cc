// Merging a frame's substeps into one event per pair and change, so that a contact that
// flickers within a frame neither begins twice nor ends without having begun.
#include "physics/contact.h"

#include <algorithm>
#include <map>
#include <optional>
#include <tuple>

namespace shaker::physics {

namespace {

using Key = std::pair<int, int>;

const Contact* find(const std::vector<Contact>& touching, Key k) {
  const auto it =
      std::lower_bound(touching.begin(), touching.end(), k,
                       [](const Contact& c, Key key) { return std::make_pair(c.a, c.b) < key; });
  return it != touching.end() && it->a == k.first && it->b == k.second ? &*it : nullptr;
}

// The pair over the frame: where it first touched, last touched, and the substep after that.
struct PairHistory {
  std::optional<size_t> first, last;
  double impulse = 0.0;
};

ContactEvent event(double t, ContactPhase phase, const Contact& c,
                   const std::vector<std::string>& names) {
  return {t, phase, names[c.a], names[c.b], c};
}

}  // namespace

std::vector<ContactEvent> merge_frame(const std::vector<Contact>& before,
                                      const std::vector<SubstepContacts>& substeps, double frame_t,
                                      bool persist, const std::vector<std::string>& names) {
  std::map<Key, PairHistory> pairs;
  for (const Contact& c : before) pairs[{c.a, c.b}];
  for (size_t i = 0; i < substeps.size(); ++i)
    for (const Contact& c : substeps[i].touching) {
      PairHistory& h = pairs[{c.a, c.b}];
      if (!h.first) h.first = i;
      h.last = i;
      h.impulse += c.impulse;
    }
  std::vector<ContactEvent> out;
  const size_t n = substeps.size();
  for (const auto& [key, h] : pairs) {
    const Contact* start = find(before, key);
    const bool at_end = n > 0 ? h.last == n - 1 : start != nullptr;
    if (!start && h.first)
      out.push_back(event(substeps[*h.first].t, ContactPhase::kBegin,
                          *find(substeps[*h.first].touching, key), names));
    if (!at_end && (start || h.first)) {
      const Contact& last = h.last ? *find(substeps[*h.last].touching, key) : *start;
      const size_t after = h.last ? *h.last + 1 : 0;
      out.push_back(event(substeps[after].t, ContactPhase::kEnd, last, names));
    }
    if (persist && start && at_end) {
      ContactEvent e = event(frame_t, ContactPhase::kPersist,
                             n > 0 ? *find(substeps[n - 1].touching, key) : *start, names);
      e.contact.impulse = h.impulse;
      out.push_back(e);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const ContactEvent& x, const ContactEvent& y) {
    return std::make_tuple(x.t, x.contact.a, x.contact.b, int(x.phase)) <
           std::make_tuple(y.t, y.contact.a, y.contact.b, int(y.phase));
  });
  return out;
}

const char* contact_phase_name(ContactPhase phase) {
  switch (phase) {
    case ContactPhase::kBegin:
      return "contact-begin";
    case ContactPhase::kPersist:
      return "contact-persist";
    case ContactPhase::kEnd:
      return "contact-end";
  }
  return "?";
}

}  // namespace shaker::physics
