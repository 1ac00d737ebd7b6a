// Compiled only by the layering test, as its control case: control may see the model, so this builds.
#include "model/mixer.h"
