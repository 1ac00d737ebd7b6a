#include <stdexcept>

#include "plant/bullet_plant.h"
#include "plant/paper_plant.h"
#include "plant/plant.h"
#include "plant/rigid_plant.h"

namespace xquad {

std::unique_ptr<Plant> MakePlant(PlantKind kind, const Airframe& a, Translation translation) {
  switch (kind) {
    case PlantKind::kBullet:
      return std::make_unique<BulletPlant>(a, translation);
    case PlantKind::kRigid:
      return std::make_unique<RigidPlant>(a, translation);
    case PlantKind::kPaper:
      return std::make_unique<PaperPlant>(a, translation);
  }
  throw std::logic_error("unknown plant kind");
}

}  // namespace xquad
