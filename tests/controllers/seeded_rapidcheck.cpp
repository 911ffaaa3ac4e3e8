// Fixes RapidCheck's seed for these test programs so that every run draws the same cases.
// RC_PARAMS set in the environment still wins (e.g. RC_PARAMS="seed=7 max_success=1000").

#include <cstdlib>

namespace {

struct DefaultRapidCheckSeed {
  DefaultRapidCheckSeed() { ::setenv("RC_PARAMS", "seed=20240611", /*overwrite=*/0); }
};

// RapidCheck reads RC_PARAMS lazily, on the first property, which runs after static initialisation.
const DefaultRapidCheckSeed default_seed;

}  // namespace
