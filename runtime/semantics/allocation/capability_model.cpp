#include <rapteam/allocation/capability_model.hpp>

namespace rapteam::allocation {

double RosterCapabilityModel::capability(const CapabilityQuery& query) const {
  if (query.known != nullptr) {
    if (const double* reported = query.known->capability(query.capability)) {
      return *reported;
    }
  }
  return query.rap.capability(query.capability);
}

}  // namespace rapteam::allocation
