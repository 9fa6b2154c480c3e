// Name lookup for the pair-correlation families.
#include "continuum/pair_correlation.hpp"

namespace granflux {

const char* chi_description(ChiKind k) {
  return k == ChiKind::Henderson ? "Henderson (1 - 7 phi/16)/(1 - phi)^2"
                                 : "Henderson to phi_f = 0.69, then a + b/(phi_c - phi), phi_c = "
                                   "0.82, C1 at phi_f (Torquato form; constants unverified)";
}

}  // namespace granflux
