// A fixture for tests/layers: the plain sdv library reaching into the runtime. Never compiled.
#include <rapteam/sdv/ensemble.hpp>
#include "../../../runtime/xml/parser.cpp"
#include <rapteam/top/loader.hpp>
