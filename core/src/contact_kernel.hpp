#pragma once
// The contact force kernels, inlined into the force loop. The loop is instantiated once
// per law combination (dispatch once per step, not once per contact; style.md section 9).
#include <algorithm>
#include <cmath>

#include "bulkshift/core/contact_laws.hpp"

namespace bulkshift::core::detail {

/// Normal part: elastic force, damping coefficient, tangent stiffness S_n, Mindlin
/// contact radius a, and stored elastic energy.
struct NormalPart {
  double fEl, eta, sN, a, energy;
};

template <NormalLaw N>
inline NormalPart normalPart(const PairParams& p, const ContactInput& in) {
  const double xi = in.xi;
  if constexpr (N == NormalLaw::Hertz) {
    // F_el = 4/3 E* sqrt(R*) xi^1.5 = K a xi with a = sqrt(R* xi); secant k = K a;
    // eta = c(e) sqrt(m* k_secant) (constant restitution, c calibrated with clipping).
    const double a = std::sqrt(in.rStar * xi);
    const double kSec = p.hertzK * a;
    return {kSec * xi, p.dampC * std::sqrt(in.mStar * kSec), 1.5 * kSec, a, 0.4 * kSec * xi * xi};
  } else if constexpr (N == NormalLaw::Seed) {
    // F = k_n xi^1.5 + gamma_n xi^0.5 xi_dot (Kuwabara-Kono), k_n raw or 4/3 E* sqrt(R*).
    const double sx = std::sqrt(xi);
    const double kn = p.rawKn > 0.0 ? p.rawKn : p.hertzK * std::sqrt(in.rStar);
    const double kSec = kn * sx;
    return {kSec * xi, p.rawGammaN * sx, 1.5 * kSec, std::sqrt(in.rStar * xi), 0.4 * kSec * xi * xi};
  } else {
    // F = k xi + gamma xi_dot; k raw or the Hertz-equivalent at the characteristic speed
    // v_c: k = 16/15 E* sqrt(R*) (15 m* v_c^2 / (16 E* sqrt(R*)))^(1/5) (Chrono's Hooke).
    double k = p.rawKn;
    if (k <= 0.0) {
      const double es = p.eStar * std::sqrt(in.rStar);
      k = 16.0 / 15.0 * es *
          std::pow(15.0 * in.mStar * kLinearCharacteristicSpeed * kLinearCharacteristicSpeed / (16.0 * es), 0.2);
    }
    const double eta = p.rawGammaN > 0.0 ? p.rawGammaN : p.dampC * std::sqrt(in.mStar * k);
    return {k * xi, eta, k, std::sqrt(in.rStar * xi), 0.5 * k * xi * xi};
  }
}

template <NormalLaw N, TangentialLaw T, RollingLaw R>
inline void contactKernel(const PairParams& p, const ContactInput& in, ContactHistory& h, double dt,
                          ContactOutput& out) {
  const NormalPart np = normalPart<N>(p, in);
  // Total normal force, never attractive. xi_dot = -vn.
  const double fTotal = np.fEl - np.eta * in.vn;
  const double fn = fTotal > 0.0 ? fTotal : 0.0;
  out.fn = fn;
  // Dissipated by the normal dashpot (with clipping): (F_n - F_el) * dxi.
  double diss = (fn - np.fEl) * (-in.vn) * dt;
  double elastic = np.energy;

  if constexpr (T == TangentialLaw::Mindlin) {
    double kt = p.rawKt;
    if (kt <= 0.0) kt = (N == NormalLaw::Linear) ? (2.0 / 7.0) * np.sN : 8.0 * p.gStar * np.a;
    const double etaT = p.tangentialDamping * np.eta;
    const double xiOld = h.xiT;
    // Mindlin's k_t = 8 G* a changes with the overlap: the spring's stored energy changes
    // by 0.5 (k_t - k_t,old) xi_t^2 with no work done. Book it with the dissipation so
    // the ledger closes (it is the model's, not a physical, loss or gain).
    if (p.rawKt <= 0.0 && N != NormalLaw::Linear && xiOld != 0.0) {
      const double xo = std::max(0.0, in.xi + in.vnMid * dt);
      const double ktOld = 8.0 * p.gStar * std::sqrt(in.rStar * xo);
      diss += 0.5 * (ktOld - kt) * xiOld * xiOld;
    }
    const double xiTrial = h.xiT + in.vtMid * dt;
    const double fTrial = -kt * xiTrial - etaT * in.vt;
    if (std::abs(fTrial) <= p.muS * fn) {
      h.xiT = xiTrial;
      out.ft = fTrial;
      diss += etaT * in.vt * in.vt * dt;
    } else {
      // Sliding: the force is the dynamic Coulomb force, the spring is truncated to match
      // it and the dashpot is dropped (LIGGGHTS/MUSEN); the lost spring length is slip.
      const double ft = std::copysign(p.muD * fn, fTrial);
      const double xiNew = -ft / kt;
      // Work of the spring force over the lost length, with the force averaged over the
      // step (the cap can shrink under a loaded spring at the end of a contact).
      diss += 0.5 * kt * (xiOld + xiNew) * (xiTrial - xiNew);
      h.xiT = xiNew;
      out.ft = ft;
    }
    elastic += 0.5 * kt * h.xiT * h.xiT;
  } else {
    // Seed: F_t = -min(|gamma_s u_s|, mu |F_n|) sign(u_s); no spring, so a steady load
    // below mu F_n creeps at u* = W / gamma_s (docs/contact-laws.md).
    const double gs = p.rawGammaS > 0.0 ? p.rawGammaS : np.eta;
    const double mag = std::min(gs * std::abs(in.vt), p.muD * fn);
    out.ft = -std::copysign(mag, in.vt);
    diss += mag * std::abs(in.vt) * dt;
  }

  if constexpr (R == RollingLaw::Epsd) {
    if (p.muR > 0.0) {
      // EPSD (type C): spring k_r = 2.25 S_n mu_r^2 R*^2 on the relative rotation, capped
      // at mu_r R* F_n, with a dashpot eta_r * 2 sqrt(I* k_r) dropped at full mobilisation.
      const double kr = 2.25 * np.sN * p.muR * p.muR * in.rStar * in.rStar;
      const double mMax = p.muR * in.rStar * fn;
      const double mOld = h.mR;
      if (N != NormalLaw::Linear && mOld != 0.0 && kr > 0.0) {
        // k_r ~ S_n ~ sqrt(xi) for Hertz and Seed: stored energy 0.5 M^2/k_r changes with it.
        const double xo = std::max(0.0, in.xi + in.vnMid * dt);
        const double krOld = kr * std::sqrt(xo / in.xi);
        if (krOld > 0.0) diss += -0.5 * mOld * mOld * (1.0 / kr - 1.0 / krOld);
      }
      const double mTrial = h.mR - kr * in.wRelMid * dt;
      if (std::abs(mTrial) <= mMax) {
        h.mR = mTrial;
        const double cr = p.etaR * 2.0 * std::sqrt(in.iStar * kr);
        out.mr = mTrial - cr * in.wRel;
        diss += cr * in.wRel * in.wRel * dt;
      } else {
        const double m = std::copysign(mMax, mTrial);
        diss += 0.5 * (mOld + m) * (mTrial - m) / kr;
        h.mR = m;
        out.mr = m;
      }
      if (kr > 0.0) elastic += 0.5 * h.mR * h.mR / kr;
    } else {
      h.mR = 0.0;
      out.mr = 0.0;
    }
  } else {
    out.mr = 0.0;
  }
  out.dissipated = diss;
  out.elastic = elastic;
}

/// Calls f.template operator()<N, T, R>() for the model's law combination: the one switch
/// from run-time law choices to an instantiated kernel (once per pass, not per contact).
template <class F>
void dispatchLaws(const ContactModel& cm, F&& f) {
  using N = NormalLaw;
  using T = TangentialLaw;
  using R = RollingLaw;
  auto withR = [&]<N n, T t>() {
    if (cm.rolling == R::Epsd) f.template operator()<n, t, R::Epsd>();
    else f.template operator()<n, t, R::None>();
  };
  auto withT = [&]<N n>() {
    if (cm.tangential == T::Mindlin) withR.template operator()<n, T::Mindlin>();
    else withR.template operator()<n, T::ViscousCoulomb>();
  };
  switch (cm.normal) {
    case N::Hertz: withT.template operator()<N::Hertz>(); break;
    case N::Seed: withT.template operator()<N::Seed>(); break;
    case N::Linear: withT.template operator()<N::Linear>(); break;
  }
}

}  // namespace bulkshift::core::detail
