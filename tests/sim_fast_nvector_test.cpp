// The 7-component N_Vector operations of the trajectory (sim/src/fast_nvector.h, internal to sim/)
// give what SUNDIALS' own serial operations give, on random vectors: the same numbers to the
// rounding of a different summation order (measured: equal), and the aliasing nvector_serial allows.
#include "fast_nvector.h"

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "sim/trajectory.h"

namespace crashfit::sim {
namespace sim_fast_nvector_test {

constexpr int N = kTrajectoryStateSize;

struct Vectors {
  SUNContext ctx = nullptr;
  std::array<N_Vector, 6> fast{};  // with the installed operations
  std::array<N_Vector, 6> plain{};  // nvector_serial as built
  Vectors() {
    SUNContext_Create(nullptr, &ctx);
    std::mt19937_64 rng(20180521);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (std::size_t k = 0; k < fast.size(); ++k) {
      fast[k] = N_VNew_Serial(N, ctx);
      plain[k] = N_VNew_Serial(N, ctx);
      install_fast_nvector_ops(fast[k]);
      for (int i = 0; i < N; ++i) NV_Ith_S(fast[k], i) = NV_Ith_S(plain[k], i) = u(rng) + (k == 5 ? 4.0 : 0.0);
    }
  }
  ~Vectors() {
    for (std::size_t k = 0; k < fast.size(); ++k) {
      N_VDestroy(fast[k]);
      N_VDestroy(plain[k]);
    }
    SUNContext_Free(&ctx);
  }
  void expect_same(int k, const char* op) const {
    for (int i = 0; i < N; ++i) EXPECT_DOUBLE_EQ(NV_Ith_S(fast[k], i), NV_Ith_S(plain[k], i)) << op << " [" << i << "]";
  }
};

TEST(FastNvector, ElementwiseOperationsMatchNvectorSerial) {
  Vectors v;
  auto& f = v.fast;
  auto& p = v.plain;
  N_VLinearSum(0.7, f[0], -1.3, f[1], f[2]);
  N_VLinearSum_Serial(0.7, p[0], -1.3, p[1], p[2]);
  v.expect_same(2, "linear_sum");
  N_VProd(f[0], f[1], f[3]);
  N_VProd_Serial(p[0], p[1], p[3]);
  v.expect_same(3, "prod");
  N_VDiv(f[0], f[5], f[3]);  // vector 5 has no zero component (its entries lie in [1, 7])
  N_VDiv_Serial(p[0], p[5], p[3]);
  v.expect_same(3, "div");
  N_VScale(2.5, f[1], f[3]);
  N_VScale_Serial(2.5, p[1], p[3]);
  v.expect_same(3, "scale");
  N_VAbs(f[0], f[3]);
  N_VAbs_Serial(p[0], p[3]);
  v.expect_same(3, "abs");
  N_VInv(f[5], f[3]);
  N_VInv_Serial(p[5], p[3]);
  v.expect_same(3, "inv");
  N_VAddConst(f[0], 0.25, f[3]);
  N_VAddConst_Serial(p[0], 0.25, p[3]);
  v.expect_same(3, "add_const");
  N_VConst(-4.0, f[4]);
  N_VConst_Serial(-4.0, p[4]);
  v.expect_same(4, "const");
}

TEST(FastNvector, ReductionsMatchNvectorSerial) {
  Vectors v;
  auto& f = v.fast;
  auto& p = v.plain;
  EXPECT_DOUBLE_EQ(N_VDotProd(f[0], f[1]), N_VDotProd_Serial(p[0], p[1]));
  EXPECT_DOUBLE_EQ(N_VMaxNorm(f[0]), N_VMaxNorm_Serial(p[0]));
  EXPECT_DOUBLE_EQ(N_VWrmsNorm(f[0], f[5]), N_VWrmsNorm_Serial(p[0], p[5]));
  EXPECT_DOUBLE_EQ(N_VWSqrSumLocal(f[0], f[5]), N_VWSqrSumLocal_Serial(p[0], p[5]));
  EXPECT_DOUBLE_EQ(N_VMin(f[1]), N_VMin_Serial(p[1]));
}

TEST(FastNvector, FusedOperationsMatchNvectorSerialAlsoInPlace) {
  Vectors v;
  auto& f = v.fast;
  auto& p = v.plain;
  sunrealtype c[3] = {0.5, -2.0, 1.25};
  N_Vector xf[3] = {f[0], f[1], f[2]}, xp[3] = {p[0], p[1], p[2]};
  N_VLinearCombination(3, c, xf, f[3]);
  N_VLinearCombination_Serial(3, c, xp, p[3]);
  v.expect_same(3, "linear_combination");
  // z is one of the X_j (CVODE does this): the sum is formed before it is stored.
  N_VLinearCombination(3, c, xf, f[0]);
  N_VLinearCombination_Serial(3, c, xp, p[0]);
  v.expect_same(0, "linear_combination in place");
  sunrealtype a[2] = {0.3, -0.9};
  N_Vector yf[2] = {f[1], f[2]}, yp[2] = {p[1], p[2]}, zf[2] = {f[1], f[4]}, zp[2] = {p[1], p[4]};
  N_VScaleAddMulti(2, a, f[3], yf, zf);  // Z_0 is Y_0
  N_VScaleAddMulti_Serial(2, a, p[3], yp, zp);
  v.expect_same(1, "scale_add_multi in place");
  v.expect_same(4, "scale_add_multi");
}

}  // namespace sim_fast_nvector_test
}  // namespace crashfit::sim
