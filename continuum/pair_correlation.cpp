// Name lookup for the pair-correlation families.
#include "continuum/pair_correlation.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace granflux {

ChiKind chi_kind_from_name(const std::string& name) {
  if (name == "henderson") return ChiKind::Henderson;
  if (name == "divergent") return ChiKind::Divergent;
  throw InputError(fmt::format("closure.chi = \"{}\" is not known (allowed: henderson, divergent)", name));
}

const char* chi_description(ChiKind k) {
  return k == ChiKind::Henderson
             ? "Henderson (1 - 7 phi/16)/(1 - phi)^2"
             : "Henderson to phi_f = 0.69, then a + b/(phi_c - phi), phi_c = 0.82, C1 at phi_f (Torquato form; constants unverified)";
}

}  // namespace granflux
