// Adam (adam.h) on a 3-element vector for three steps against a hand
// computation in double, and a restored Adam (AdamState) continuing exactly
// like the original.
//
// adam.h folds the bias corrections into the step size and epsilon:
//   lr_t = lr sqrt(c2) / c1, eps_t = eps sqrt(c2), c1 = 1 - b1^t, c2 = 1 - b2^t,
//   p -= lr_t m / (sqrt(v) + eps_t),
// which is the textbook p -= lr m_hat / (sqrt(v_hat) + eps) with
// m_hat = m / c1, v_hat = v / c2 (multiply numerator and denominator by
// sqrt(c2) / c1). The expected numbers below use the textbook form.
#include <gtest/gtest.h>

#include <cmath>

#include "doda/train/adam.h"

namespace atc::train {
namespace {

// Tolerances. Adam works in float32 and rounds the betas to float for the
// moment updates while its bias corrections use them in double: 0.999f is
// 0.999000012875, so 1 - beta2 is 0.000999987125, and v comes out 1.29e-5
// (relative) below the double value; sqrt(v_hat) is then 6.4e-6 low and
// each step 6.4e-6 long, at most 0.1 * 6.4e-6 = 6.4e-7 per step here. With
// float roundings of parameters near 1-2 (ulp 1.2e-7-2.4e-7) three steps
// stay within 3e-6 absolute, far below what a wrong term makes (a missing
// bias correction or epsilon in another place moves a parameter by more
// than 1e-3 here). v within 2e-5 relative, m within 1e-6 (1 - 0.9f is off
// by only 2.4e-7).
constexpr double kTol = 3e-6;
constexpr double kRelV = 2e-5, kRelM = 1e-6;

AdamConfig config() {
  AdamConfig c;
  c.learning_rate = 0.1;  // large, so every step moves well above float noise
  c.beta1 = 0.9;
  c.beta2 = 0.999;
  c.epsilon = 1e-7;
  return c;
}

nn::Vector<float> vec(float a, float b, float c) {
  nn::Vector<float> v(3);
  v << a, b, c;
  return v;
}

// The third element's gradient (1e-6) is of the order of epsilon, so
// epsilon's place in the formula shows in it.
const nn::Vector<float> kG1 = vec(0.5f, -1.0f, 1e-6f);
const nn::Vector<float> kG2 = vec(0.25f, 2.0f, -1e-6f);
const nn::Vector<float> kG3 = vec(-0.5f, 0.0f, 3e-6f);

TEST(Adam, ThreeStepsMatchAHandComputation) {
  Adam adam(3, config());
  nn::Vector<float> p = vec(1.0f, -2.0f, 0.5f);

  // t=1: c1 = 0.1, c2 = 0.001; m = 0.1 g, v = 0.001 g^2, so m_hat = g,
  // sqrt(v_hat) = |g| and the step is 0.1 g / (|g| + 1e-7):
  //   0.05/0.5000001 = 0.09999998000000400; -0.1/1.0000001 = -0.09999999000000100;
  //   1e-7/1.1e-6 = 0.09090909090909091 (epsilon takes 1/11 off).
  adam.step(p, kG1);
  EXPECT_EQ(adam.steps(), 1);
  EXPECT_NEAR(p(0), 1.0 - 0.09999998000000400, kTol);   // 0.900000020
  EXPECT_NEAR(p(1), -2.0 + 0.09999999000000100, kTol);  // -1.900000010
  EXPECT_NEAR(p(2), 0.5 - 0.09090909090909091, kTol);   // 0.409090909

  // t=2: c1 = 1 - 0.81 = 0.19, c2 = 1 - 0.998001 = 0.001999.
  //   m = 0.9 m + 0.1 g: 0.045 + 0.025 = 0.07; -0.09 + 0.2 = 0.11; 9e-8 - 1e-7 = -1e-8
  //   v = 0.999 v + 0.001 g^2: 0.00024975 + 0.0000625 = 0.00031225;
  //       0.000999 + 0.004 = 0.004999; 0.999e-15 + 1e-15 = 1.999e-15
  //   m_hat = m / 0.19: 0.36842105263, 0.57894736842, -5.2631578947e-8
  //   sqrt(v_hat) = sqrt(v / 0.001999): 0.39522538070, 1.58137610175, 1e-6
  //   step = 0.1 m_hat / (sqrt(v_hat) + 1e-7):
  //     0.036842105263/0.39522548070 = 0.09321794030
  //     0.057894736842/1.58137620175 = 0.03661035039
  //     -5.2631578947e-9/1.1e-6      = -0.00478468900
  adam.step(p, kG2);
  EXPECT_EQ(adam.steps(), 2);
  EXPECT_NEAR(p(0), 0.90000002000 - 0.09321794030, kTol);  // 0.80678207970
  EXPECT_NEAR(p(1), -1.90000001000 - 0.03661035039, kTol);  // -1.93661036039
  EXPECT_NEAR(p(2), 0.40909090909 + 0.00478468900, kTol);   // 0.41387559809

  // t=3: c1 = 1 - 0.729 = 0.271, c2 = 1 - 0.997002999 = 0.002997001.
  //   m: 0.063 - 0.05 = 0.013; 0.099 + 0 = 0.099; -9e-9 + 3e-7 = 2.91e-7
  //   v: 0.00031193775 + 0.00025 = 0.00056193775; 0.004994001 + 0 = 0.004994001;
  //      1.997001e-15 + 9e-15 = 1.0997001e-14
  //   m_hat = m / 0.271: 0.04797047970, 0.36531365314, 1.0738007380e-6
  //   sqrt(v_hat) = sqrt(v / 0.002997001): 0.43301272597, 1.29086512748, 1.9155508639e-6
  //   step: 0.004797047970/0.43301282597 = 0.01107830457
  //         0.036531365314/1.29086522748 = 0.02829990656
  //         1.0738007380e-7/2.0155508639e-6 = 0.05327579459
  adam.step(p, kG3);
  EXPECT_EQ(adam.steps(), 3);
  EXPECT_NEAR(p(0), 0.80678207970 - 0.01107830457, kTol);   // 0.79570377513
  EXPECT_NEAR(p(1), -1.93661036039 - 0.02829990656, kTol);  // -1.96491026695
  EXPECT_NEAR(p(2), 0.41387559809 - 0.05327579459, kTol);   // 0.36059980350

  // The moments it would save, from the t=3 lines above.
  const AdamState s = adam.state();
  EXPECT_EQ(s.t, 3);
  const double m[3] = {0.013, 0.099, 2.91e-7}, v[3] = {0.00056193775, 0.004994001, 1.0997001e-14};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.m(i), m[i], kRelM * std::abs(m[i])) << i;
    EXPECT_NEAR(s.v(i), v[i], kRelV * std::abs(v[i])) << i;
  }
}

// A resumed training run: Adam rebuilt from the state after two steps takes
// the next two steps bit for bit like the one that never stopped.
TEST(Adam, RestoredFromItsStateContinuesExactly) {
  Adam original(3, config());
  nn::Vector<float> p = vec(1.0f, -2.0f, 0.5f);
  original.step(p, kG1);
  original.step(p, kG2);

  Adam restored(config(), original.state());
  EXPECT_EQ(restored.steps(), 2);
  nn::Vector<float> q = p;
  for (const nn::Vector<float>& g : {kG3, kG1}) {
    original.step(p, g);
    restored.step(q, g);
    EXPECT_EQ(p, q);
  }
  EXPECT_EQ(restored.steps(), 4);
  EXPECT_EQ(restored.state().m, original.state().m);
  EXPECT_EQ(restored.state().v, original.state().v);

  // The state matters: a fresh Adam from the same parameters steps
  // differently (its t=1 step is 0.1 sign(g) almost whatever g).
  Adam fresh(3, config());
  nn::Vector<float> a = q, b = q;
  restored.step(a, kG3);
  fresh.step(b, kG3);
  EXPECT_GT((a - b).cwiseAbs().maxCoeff(), 1e-3f);
}

}  // namespace
}  // namespace atc::train
