#pragma once
// A geometry header that uses the engine: the layer test must reject it.
#include "engine/explore/explorer.hpp"
