// Compiled only by the layering test: control may not see the plant (or Bullet). This include must fail.
#include "plant/plant.h"
