// The pages every rapteam web server ships (runtime/web/static): common.js (sign-in, the
// WebSocket, refusals), style.css, and the team view (team.html, team.js). Compiled into the
// library by cmake/EmbedWebAssets.cmake; a component adds its own pages the same way.
#pragma once

#include <vector>

#include <rapteam/web/server.hpp>

namespace rapteam::web::assets {

std::vector<Asset> common();

}  // namespace rapteam::web::assets
