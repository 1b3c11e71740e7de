// with_precision picks the scalar type by significand bits and gives mpfr_float the
// precision asked for (as Boost 1.74 can: at least `bits`, at most 4 more), in the calling
// thread and in others; MpfrPrecision restores what it replaced.
#include "test_support.hpp"

#include <boost/math/constants/constants.hpp>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <typeinfo>
#include <vector>

namespace shadeproof::formulas::testing {
namespace {

// The precision of a value's MPFR backend.
long precision_of(const mpfr_float& x) { return static_cast<long>(mpfr_get_prec(x.backend().data())); }

struct Chosen {
  std::string type;
  int bits;
  long value_bits;  // mpfr: the precision of sqrt(2) computed inside; otherwise the digits
};

Chosen choose(int bits) {
  return with_precision(bits, []<class S>() {
    using std::sqrt;
    long value_bits = std::numeric_limits<S>::digits;
    if constexpr (is_mpfr_v<S>) value_bits = precision_of(sqrt(S(2)));
    return Chosen{typeid(S).name(), significand_bits<S>(), value_bits};
  });
}

TEST(WithPrecision, PicksTheTypeByBits) {
  EXPECT_EQ(choose(24).type, typeid(float).name());
  EXPECT_EQ(choose(53).type, typeid(double).name());
  EXPECT_EQ(choose(64).type, typeid(long double).name());
  EXPECT_EQ(choose(113).type, typeid(float128).name());
  EXPECT_EQ(choose(200).type, typeid(mpfr_float).name());
  EXPECT_EQ(choose(24).bits, 24);
  EXPECT_EQ(choose(53).bits, 53);
  EXPECT_EQ(choose(64).bits, 64);
  EXPECT_EQ(choose(113).bits, 113);
  EXPECT_EQ(scalar_name(24), "float");
  EXPECT_EQ(scalar_name(53), "double");
  EXPECT_EQ(scalar_name(64), "long double");
  EXPECT_EQ(scalar_name(113), "float128");
  EXPECT_EQ(scalar_name(200), "mpfr");
}

TEST(WithPrecision, MpfrValuesCarryAtLeastTheBitsAskedFor) {
  for (const int bits : {16, 32, 100, 128, 200, 226, 256, 512, 1000}) {
    const Chosen c = choose(bits);
    EXPECT_GE(c.bits, bits);
    EXPECT_LE(c.bits, bits + 4) << "Boost 1.74 counts MPFR precision in decimal digits";
    EXPECT_EQ(c.value_bits, c.bits) << "results of arithmetic keep the scope's precision";
  }
  // 201 and 257 bits are reachable exactly.
  EXPECT_EQ(choose(201).bits, 201);
  EXPECT_EQ(choose(257).bits, 257);
}

TEST(MpfrPrecision, RestoresThePreviousDefaultAndNests) {
  const int before = significand_bits<mpfr_float>();
  const mpfr_prec_t mpfr_before = mpfr_get_default_prec();
  {
    const MpfrPrecision outer(300);
    const int outer_bits = significand_bits<mpfr_float>();
    EXPECT_GE(outer_bits, 300);
    EXPECT_EQ(mpfr_get_default_prec(), outer_bits);
    {
      const MpfrPrecision inner(100);  // nested in the same thread: allowed
      EXPECT_GE(significand_bits<mpfr_float>(), 100);
      EXPECT_LT(significand_bits<mpfr_float>(), 105);
    }
    EXPECT_EQ(significand_bits<mpfr_float>(), outer_bits);
  }
  EXPECT_EQ(significand_bits<mpfr_float>(), before);
  EXPECT_EQ(mpfr_get_default_prec(), mpfr_before);
}

TEST(MpfrPrecision, PiAtTheScopesPrecision) {
  const MpfrPrecision scope(256);
  const mpfr_float pi = boost::math::constants::pi<mpfr_float>();
  mpfr_t exact;
  mpfr_init2(exact, precision_of(pi));
  mpfr_const_pi(exact, MPFR_RNDN);
  EXPECT_EQ(precision_of(pi), significand_bits<mpfr_float>());
  EXPECT_EQ(mpfr_cmp(exact, pi.backend().data()), 0);
  mpfr_clear(exact);
}

TEST(WithPrecision, WorksFromAnotherThread) {
  Chosen in_thread{};
  mpfr_prec_t mpfr_default_in_thread = 0;
  std::thread worker([&] {
    in_thread = choose(300);
    const MpfrPrecision scope(150);
    mpfr_default_in_thread = mpfr_get_default_prec();
  });
  worker.join();
  EXPECT_EQ(in_thread.type, typeid(mpfr_float).name());
  EXPECT_GE(in_thread.bits, 300);
  EXPECT_EQ(in_thread.value_bits, in_thread.bits);
  EXPECT_GE(mpfr_default_in_thread, 150);
  EXPECT_LT(mpfr_default_in_thread, 155);
}

TEST(MpfrPrecision, ThreadsShareOnePrecisionAndRefuseAnother) {
  const MpfrPrecision scope(256);
  const mpfr_float root2 = sqrt(mpfr_float(2));
  std::atomic<int> wrong{0};
  std::vector<std::thread> workers;
  for (int t = 0; t < 2; ++t) {
    workers.emplace_back([&] {
      for (int i = 0; i < 200; ++i) {
        const MpfrPrecision task(256);  // what every task of a parallel render does
        const mpfr_float r = sqrt(mpfr_float(2));
        if (precision_of(r) != precision_of(root2) || r != root2) ++wrong;
      }
    });
  }
  for (auto& w : workers) w.join();
  EXPECT_EQ(wrong.load(), 0);
  // A different precision while this thread computes at 256 bits would change this thread's
  // values: refused.
  bool refused = false;
  std::thread other([&] {
    try {
      const MpfrPrecision task(512);
    } catch (const std::logic_error&) {
      refused = true;
    }
  });
  other.join();
  EXPECT_TRUE(refused);
  EXPECT_EQ(significand_bits<mpfr_float>(), precision_of(root2));
}

}  // namespace
}  // namespace shadeproof::formulas::testing
