#pragma once
// The per-step contact statistics of the paper's Fig. 11, with YADE's definitions
// (Law2_ScGeom_MindlinPhysCDM_HertzMindlinCDM::ratioYieldingContacts / ratioSlidingContacts):
// every contact counts, zero-force ones inside the CDM's permanent overlap included, sphere-sphere
// and sphere-wall alike. "Yielding" means it took the yield branch in the last step; a contact in the
// zero-force range keeps the flags of its last loaded step (YADE does not touch them there).
// With no contacts the ratios and the mean are 0 (YADE divides 0 by 0).
#include <cstddef>

#include "ballast/dem/contact/pair_list.h"

namespace ballast::dem {

struct ContactStatistics {
  std::size_t contacts = 0;
  std::size_t yielding = 0;
  std::size_t sliding = 0;
  double normal_force_sum = 0;  // N

  double yielding_ratio() const { return contacts ? double(yielding) / double(contacts) : 0.0; }
  double sliding_ratio() const { return contacts ? double(sliding) / double(contacts) : 0.0; }
  double mean_normal_force() const { return contacts ? normal_force_sum / double(contacts) : 0.0; }

  ContactStatistics& operator+=(const ContactStatistics& o);
};

// Over the pairs of one list (sphere pairs or wall pairs) after a force evaluation.
ContactStatistics contact_statistics(const PairList& pairs);

}  // namespace ballast::dem
