// Unit tests of the contact-law module: the registry table, mixing, the kernels' basic
// properties (never attractive, Coulomb cap, EPSD cap). Golden-force checks use values
// computed by hand from the equations in docs/contact-laws.md.
#include <gtest/gtest.h>

#include <cmath>

#include "bulkshift/core/contact_laws.hpp"
#include "bulkshift/core/diagnostics.hpp"

using namespace bulkshift::core;

TEST(LawRegistry, EveryEnumHasOneRow) {
  for (auto n : {NormalLaw::Hertz, NormalLaw::Seed, NormalLaw::Linear}) {
    const auto name = lawName(n);
    ASSERT_NE(findLaw("normal", name), nullptr) << name;
    EXPECT_EQ(findLaw("normal", name)->id, static_cast<int>(n));
  }
  for (auto t : {TangentialLaw::Mindlin, TangentialLaw::ViscousCoulomb})
    EXPECT_EQ(findLaw("tangential", lawName(t))->id, static_cast<int>(t));
  for (auto r : {RollingLaw::Epsd, RollingLaw::None}) EXPECT_EQ(findLaw("rolling", lawName(r))->id, static_cast<int>(r));
  EXPECT_EQ(findLaw("normal", "nonsense"), nullptr);
  // Names are unique within a kind.
  const auto reg = lawRegistry();
  for (std::size_t a = 0; a < reg.size(); ++a)
    for (std::size_t b = a + 1; b < reg.size(); ++b)
      EXPECT_FALSE(reg[a].kind == reg[b].kind && reg[a].name == reg[b].name);
}

TEST(Mixing, EffectiveModuliOfIdenticalMaterials) {
  MaterialSpec m;
  m.youngsModulus = 1e7;
  m.poissonRatio = 0.3;
  const PairParams p = mixPair({}, m, m, 1e-3, 1e-5);
  EXPECT_NEAR(p.eStar, 1e7 / (2 * (1 - 0.09)), 1e-6 * p.eStar);
  EXPECT_NEAR(p.gStar, 1e7 / (4 * (2 - 0.3) * 1.3), 1e-6 * p.gStar);
  EXPECT_NEAR(p.hertzK, 4.0 / 3.0 * p.eStar, 1e-9 * p.hertzK);
}

TEST(Mixing, HertzWithoutModulusIsAnInputError) {
  MaterialSpec m;
  m.youngsModulus = 0.0;
  EXPECT_THROW(mixPair({}, m, m, 1e-3, 1e-5), InputError);
  ContactModel seed{NormalLaw::Seed, TangentialLaw::ViscousCoulomb, RollingLaw::None};
  m.kn = 5e7;
  m.gammaN = 50;
  EXPECT_NO_THROW(mixPair(seed, m, m, 1e-3, 1e-5));
}

namespace {
ContactInput approach(double xi, double vn, double vt = 0.0) {
  return ContactInput{xi, vn, vt, 0.0, vn, vt, 0.0, 1e-3, 1e-5, 1e-11};
}
}  // namespace

TEST(Kernel, HertzElasticForceMatchesTheFormula) {
  MaterialSpec m;
  const PairParams p = mixPair({}, m, m, 1e-3, 1e-5);
  ContactHistory h;
  const ContactOutput o = evaluateContact({NormalLaw::Hertz, TangentialLaw::Mindlin, RollingLaw::None}, p, approach(1e-5, 0.0), h, 1e-6);
  // F = 4/3 E* sqrt(R*) xi^1.5 at zero normal velocity.
  EXPECT_NEAR(o.fn, 4.0 / 3.0 * p.eStar * std::sqrt(1e-3) * std::pow(1e-5, 1.5), 1e-12);
}

TEST(Kernel, NormalForceIsNeverAttractive) {
  MaterialSpec m;
  m.restitution = 0.3;
  for (auto law : {NormalLaw::Hertz, NormalLaw::Linear}) {
    const ContactModel cm{law, TangentialLaw::Mindlin, RollingLaw::None};
    const PairParams p = mixPair(cm, m, m, 1e-3, 1e-5);
    ContactHistory h;
    // Separating fast at a tiny overlap: the dashpot alone would pull.
    const ContactOutput o = evaluateContact(cm, p, approach(1e-9, 5.0), h, 1e-6);
    EXPECT_EQ(o.fn, 0.0);
    EXPECT_GE(o.dissipated, 0.0);
  }
}

TEST(Kernel, CoulombCapAndSpringTruncation) {
  MaterialSpec m;
  m.frictionStatic = 0.6;
  m.frictionDynamic = 0.4;
  const ContactModel cm{NormalLaw::Hertz, TangentialLaw::Mindlin, RollingLaw::None};
  const PairParams p = mixPair(cm, m, m, 1e-3, 1e-5);
  ContactHistory h;
  // A large tangential velocity over one step must slide: |F_t| = mu_d F_n.
  const ContactOutput o = evaluateContact(cm, p, approach(1e-5, 0.0, 10.0), h, 1e-5);
  EXPECT_NEAR(std::abs(o.ft), 0.4 * o.fn, 1e-12 * o.fn);
  EXPECT_LT(o.ft, 0.0);  // opposes the slip
  // A small one sticks: F_t = -k_t xi_t - eta_t v_t below mu_s F_n.
  ContactHistory h2;
  const ContactOutput s = evaluateContact(cm, p, approach(1e-5, 0.0, 1e-6), h2, 1e-5);
  EXPECT_LT(std::abs(s.ft), 0.6 * s.fn);
  EXPECT_NEAR(h2.xiT, 1e-11, 1e-20);
}

TEST(Kernel, ViscousLawHasNoHistory) {
  MaterialSpec m;
  m.gammaS = 1e-3;
  const ContactModel cm{NormalLaw::Hertz, TangentialLaw::ViscousCoulomb, RollingLaw::None};
  const PairParams p = mixPair(cm, m, m, 1e-3, 1e-5);
  ContactHistory h;
  const ContactOutput o = evaluateContact(cm, p, approach(1e-5, 0.0, 1e-3), h, 1e-5);
  EXPECT_DOUBLE_EQ(o.ft, -1e-3 * 1e-3);  // -gamma_s u_s below the cap
  EXPECT_EQ(h.xiT, 0.0);
}

TEST(Kernel, RollingTorqueIsCappedAtMuRRStarFn) {
  MaterialSpec m;
  m.rollingFriction = 0.2;
  const ContactModel cm{NormalLaw::Hertz, TangentialLaw::Mindlin, RollingLaw::Epsd};
  const PairParams p = mixPair(cm, m, m, 1e-3, 1e-5);
  ContactHistory h;
  ContactInput in = approach(1e-5, 0.0);
  in.wRel = in.wRelMid = 1e3;  // spinning fast: full mobilisation in one step
  const ContactOutput o = evaluateContact(cm, p, in, h, 1e-4);
  EXPECT_NEAR(std::abs(o.mr), 0.2 * in.rStar * o.fn, 1e-12 * o.fn);
  EXPECT_LT(o.mr, 0.0);
}
