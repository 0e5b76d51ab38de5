#include "model/geometry.hpp"

// Everything in geometry.hpp is inline: distances sit on the hot path of
// every insertion query.
