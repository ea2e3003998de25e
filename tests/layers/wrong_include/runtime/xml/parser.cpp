// A fixture for tests/layers: the xml layer reaching up to the proxy. Never compiled.
#include <rapteam/core/diagnostic.hpp>
#include <rapteam/proxy/proxy.hpp>
