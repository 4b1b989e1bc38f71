// The small pieces of the later modules that exist now.
#include <gtest/gtest.h>

#include <cmath>

#include "coart/sampling.h"
#include "muscle/controls.h"
#include "render/image_size.h"
#include "visemes/viseme_class.h"

using namespace kouxing;

TEST(Controls, NamesRoundTripAndClamp) {
  for (int i = 0; i < muscle::kControlCount; ++i) {
    auto c = static_cast<muscle::Control>(i);
    EXPECT_EQ(muscle::controlFromName(muscle::controlName(c)), c);
  }
  EXPECT_FALSE(muscle::controlFromName("jaw_opne").has_value());
  muscle::Controls v{};
  v[0] = 1.5f;
  v[1] = -0.5f;
  v[5] = -0.5f;  // lip_tilt is signed
  v[2] = std::nanf("");
  EXPECT_EQ(muscle::clampControls(v), 3);
  EXPECT_EQ(v[0], 1.0f);
  EXPECT_EQ(v[1], 0.0f);
  EXPECT_EQ(v[2], 0.0f);
  EXPECT_EQ(v[5], -0.5f);
}

TEST(Visemes, PhoneClasses) {
  using frontend::Phone;
  EXPECT_EQ(visemes::visemeClassOf(Phone::M), visemes::VisemeClass::BPM);
  EXPECT_EQ(visemes::visemeClassOf(Phone::F), visemes::VisemeClass::F);
  EXPECT_EQ(visemes::visemeClassOf(Phone::Y), visemes::VisemeClass::UE);
  EXPECT_EQ(visemes::visemeClassOf(Phone::ApicalR), visemes::VisemeClass::API);
  EXPECT_EQ(visemes::visemeClassName(visemes::VisemeClass::ZHCHSH), "ZHCHSH");
}

TEST(Sampling, FrameTimesDoNotDrift) {
  EXPECT_EQ(coart::frameTimeMs(0, 30), 0);
  EXPECT_EQ(coart::frameTimeMs(1, 30), 33);
  EXPECT_EQ(coart::frameTimeMs(30, 30), 1000);
  EXPECT_EQ(coart::frameTimeMs(3000, 30), 100000);
  EXPECT_EQ(coart::frameTimeMs(25, 25), 1000);
  EXPECT_EQ(coart::frameCount(1000, 30), 31);
}

TEST(ImageSize, Parse) {
  EXPECT_EQ(render::parseImageSize("640x480"), (render::ImageSize{640, 480}));
  EXPECT_FALSE(render::parseImageSize("640"));
  EXPECT_FALSE(render::parseImageSize("0x480"));
  EXPECT_FALSE(render::parseImageSize("640x480x3"));
}
