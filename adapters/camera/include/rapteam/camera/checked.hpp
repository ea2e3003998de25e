// The camera library's validating constructors return rapteam::Checked (rapteam/core/checked.hpp).
#pragma once

#include <rapteam/core/checked.hpp>

namespace rapteam::camera {

using rapteam::Checked;
using rapteam::InputError;

}  // namespace rapteam::camera
