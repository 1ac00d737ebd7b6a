#include <stdexcept>

#include "plant/bullet_plant.h"
#include "plant/plant.h"

namespace xquad {

std::unique_ptr<Plant> MakePlant(PlantKind kind, const Airframe& a, Translation translation) {
  switch (kind) {
    case PlantKind::kBullet:
      return std::make_unique<BulletPlant>(a, translation);
    case PlantKind::kRigid:
    case PlantKind::kPaper:
      break;
  }
  throw std::logic_error("plant not built yet");
}

}  // namespace xquad
