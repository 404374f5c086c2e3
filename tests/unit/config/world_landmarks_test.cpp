// Every landmark in the shipped native worlds must be recognised as its own class by the
// shipped class database (paper 3.1): otherwise a demo would map doors as columns.
#include <gtest/gtest.h>

#include <string>

#include "shared/config/landmark_classes.hpp"
#include "shared/perception/landmark_classifier.hpp"
#include "shared/world/load_world.hpp"

namespace fleetmap {
namespace {

const std::string kConfig = std::string(FLEETMAP_SOURCE_DIR) + "/config";

TEST(WorldLandmarksTest, ShippedWorldLandmarksAreRecognisedAsTheirClass) {
  const perception::LandmarkClassifier classifier(
      config::LoadLandmarkClasses(kConfig + "/landmark_classes.yaml"));
  std::size_t checked = 0;
  for (const char* name : {"two_rooms.yaml", "kth_demo.yaml"}) {
    const world::World w = world::LoadWorld(kConfig + "/worlds/" + name);
    for (const auto& l : w.landmarks) {
      const auto c = classifier.Classify(l.features);
      ASSERT_EQ(c.status, perception::ClassifyStatus::kLandmark) << name << " landmark " << l.id;
      EXPECT_EQ(classifier.classes()[c.best_class].name, l.class_name) << name << " " << l.id;
      ++checked;
    }
  }
  EXPECT_GE(checked, 8u);
}

}  // namespace
}  // namespace fleetmap
