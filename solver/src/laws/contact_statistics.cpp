#include "ballast/dem/laws/contact_statistics.h"

namespace ballast::dem {

ContactStatistics& ContactStatistics::operator+=(const ContactStatistics& o) {
  contacts += o.contacts;
  yielding += o.yielding;
  sliding += o.sliding;
  normal_force_sum += o.normal_force_sum;
  return *this;
}

ContactStatistics contact_statistics(const PairList& pairs) {
  ContactStatistics s;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const ContactState& st = pairs.state[p];
    if (!in_contact(st)) continue;
    ++s.contacts;
    s.yielding += st.yielding;
    s.sliding += st.sliding;
    s.normal_force_sum += pairs.normal_force[p];
  }
  return s;
}

}  // namespace ballast::dem
