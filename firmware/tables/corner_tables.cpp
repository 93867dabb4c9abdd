#include "tables/corner_tables.hpp"

namespace kingpin::tables {
namespace {

// Internal fixed-point formats of estimate(). Every product is 32 x 32 ->
// 64 bits (one SMULL/SMLAL on a Cortex-M3), never a 128-bit Fixed product:
//   cell fraction f, 1 - f      Q30 in uint32   [0, 1]
//   cubic B-spline weights      Q30 in int32    [0, 2/3], summing to one
//   4 x 4 kernel (products)     Q30 in int32    [0, 4/9], summing to one
//   coefficients                Q16 in int32    (CornerTables::coefficients, |c| < 2^31)
//   sum of coefficient x kernel Q46 in int64    |sum| <= 2^31 x 2^30 < 2^62
// (the weights are never negative, so the kernel's magnitudes sum to one
// too and no table build_tables accepts can overflow the sum).
constexpr int kWeightBits = 30;
constexpr uint32_t kWeightOne = uint32_t{1} << kWeightBits;
constexpr int kSumBits = kWeightBits + kValueFractionBits;  // Q46
// Cell position (x - min) * inv_step: Q24 x Q24 = Q48.
constexpr int kPositionBits = 2 * Fixed::kFractionBits;

// floor(v / 2^s), 0 < s < 63, for every int64 v: v + 2^63 shifted as an
// unsigned value, so no implementation-defined shift of a negative number.
constexpr int64_t floor_shift(int64_t v, int s) {
  const uint64_t biased = static_cast<uint64_t>(v) + (uint64_t{1} << 63);
  return static_cast<int64_t>(biased >> s) - (int64_t{1} << (63 - s));
}

// round(v / 2^s), ties away from zero (as Fixed rounds), |v| < 2^62:
// floor((v + half) / 2^s) for v >= 0, floor((v + half - 1) / 2^s) below.
constexpr int64_t round_shift(int64_t v, int s) {
  return floor_shift(v + (int64_t{1} << (s - 1)) - (v < 0 ? 1 : 0), s);
}

// Uniform cubic B-spline weights of the coefficients before, at, after
// and two after the cell's first node, for fraction f (Q30), g = 1 - f:
//   w0 = g^3 / 6      w1 = f^3 / 2 - f^2 + 2/3      w3 = f^3 / 6
//   w2 = 1 - w0 - w1 - w3
// (w2 is the usual (-3f^3 + 3f^2 + 3f + 1) / 6, written so that whatever
// the others round to, the four sum to exactly one). Four products.
struct Weights {
  int32_t w[4];  // Q30
};

uint32_t product_q30(uint32_t a, uint32_t b) {
  return static_cast<uint32_t>((uint64_t{a} * b + (uint64_t{1} << (kWeightBits - 1))) >>
                               kWeightBits);
}

Weights bspline(uint32_t f) {
  constexpr uint32_t kTwoThirds = 715827883;  // 2/3 in Q30, rounded
  const uint32_t g = kWeightOne - f;
  const uint32_t f2 = product_q30(f, f);
  const uint32_t f3 = product_q30(f2, f);
  const uint32_t g3 = product_q30(product_q30(g, g), g);
  const int32_t w0 = static_cast<int32_t>((g3 + 3u) / 6u);
  const int32_t w3 = static_cast<int32_t>((f3 + 3u) / 6u);
  const int32_t w1 = static_cast<int32_t>(((f3 + 1u) >> 1) + kTwoThirds - f2);  // >= 1/6
  return {{w0, w1, static_cast<int32_t>(kWeightOne) - w0 - w1 - w3, w3}};
}

// The bicubic kernel k[j][i] = wr[j] x wt[i] (Q30; j along the rack, i along
// travel), shared by the six quantities. Each column's last entry is wt[i]
// minus the other three, so the column sums to wt[i] and the kernel to
// exactly one: rounding a product (to nearest, ties up) only moves weight
// between neighbouring coefficients, an error proportional to how much they
// differ there, not to their size.
struct Kernel {
  int32_t k[4][4];
};

int32_t kernel_entry(int32_t wr, int32_t wt) {
  const int64_t half = int64_t{1} << (kWeightBits - 1);
  return static_cast<int32_t>(floor_shift(int64_t{wr} * wt + half, kWeightBits));
}

void bicubic_kernel(const Weights& wt, const Weights& wr, Kernel& out) {
  for (int i = 0; i < 4; ++i) {
    out.k[0][i] = kernel_entry(wr.w[0], wt.w[i]);
    out.k[1][i] = kernel_entry(wr.w[1], wt.w[i]);
    out.k[2][i] = kernel_entry(wr.w[2], wt.w[i]);
    // No overflow: the weights are positive and sum to one.
    out.k[3][i] = wt.w[i] - out.k[0][i] - out.k[1][i] - out.k[2][i];
  }
}

// One quantity's 4 x 4 coefficients from `first` on (rows kTravelCoefficients
// apart, as in both tables) against the kernel (Q16 x Q30 = Q46). Written out
// in full: the target build (-Os) keeps loops and small calls, which cost
// more here than the multiply-accumulates themselves.
static_assert(kDamperCoefficients == kTravelCoefficients, "both tables' rows are alike");
int64_t patch_sum(const int32_t* first, const Kernel& k) {
  const int32_t* v0 = first;
  const int32_t* v1 = v0 + kTravelCoefficients;
  const int32_t* v2 = v1 + kTravelCoefficients;
  const int32_t* v3 = v2 + kTravelCoefficients;
  const int32_t(&k0)[4] = k.k[0];
  const int32_t(&k1)[4] = k.k[1];
  const int32_t(&k2)[4] = k.k[2];
  const int32_t(&k3)[4] = k.k[3];
  return int64_t{v0[0]} * k0[0] + int64_t{v0[1]} * k0[1] + int64_t{v0[2]} * k0[2] +
         int64_t{v0[3]} * k0[3] + int64_t{v1[0]} * k1[0] + int64_t{v1[1]} * k1[1] +
         int64_t{v1[2]} * k1[2] + int64_t{v1[3]} * k1[3] + int64_t{v2[0]} * k2[0] +
         int64_t{v2[1]} * k2[1] + int64_t{v2[2]} * k2[2] + int64_t{v2[3]} * k2[3] +
         int64_t{v3[0]} * k3[0] + int64_t{v3[1]} * k3[1] + int64_t{v3[2]} * k3[2] +
         int64_t{v3[3]} * k3[3];
}

// Position of x on the node grid: its cell (0-based: between nodes index
// and index + 1, whose coefficients start at index), its fraction (Q30),
// and whether x had to be clamped.
struct Cell {
  int index;
  uint32_t fraction;
  bool clamped;
  Fixed x;  // clamped
};

// (x - min) * inv_step is formed exactly as a 64-bit Q48 product: for tables
// from build_tables it is at most about intervals x 2^48 < 2^53. Unsigned,
// so any other table gives a bounded wrong cell, never undefined behaviour.
// Out of line: four callers (estimate, the damper and the contact tables).
[[gnu::noinline]] Cell locate(Fixed x, Fixed min, Fixed max, Fixed inv_step, int intervals) {
  Cell c = {0, 0, false, x};
  if (x < min) {
    x = min;
    c.clamped = true;
  } else if (x > max) {
    x = max;
    c.clamped = true;
  }
  c.x = x;
  const uint64_t offset = static_cast<uint64_t>(x.raw()) - static_cast<uint64_t>(min.raw());
  const uint64_t u = offset * static_cast<uint64_t>(inv_step.raw());  // Q48, >= 0
  const uint64_t last = static_cast<uint64_t>(intervals - 1);
  const uint64_t whole = (u >> kPositionBits) < last ? u >> kPositionBits : last;
  c.index = static_cast<int>(whole);
  // At the far edge u may reach (or, rounded, pass) the end of the last cell.
  const uint64_t rest = u - (whole << kPositionBits);
  const int drop = kPositionBits - kWeightBits;
  c.fraction = rest >= (uint64_t{1} << kPositionBits)
                   ? kWeightOne
                   : static_cast<uint32_t>((rest + (uint64_t{1} << (drop - 1))) >> drop);
  return c;
}

// Half an inverse step (> 0: from build_tables), truncated: the contact
// table's nodes are two steps apart.
Fixed half_of(Fixed inv_step) {
  return Fixed::from_raw(static_cast<int64_t>(static_cast<uint64_t>(inv_step.raw()) >> 1));
}

}  // namespace

Fixed node_travel(const CornerTables& t, int i) {
  return t.domain.travel_min + Fixed::from_int(i) * t.travel_step;
}

Fixed node_rack(const CornerTables& t, int j) {
  return t.domain.rack_min + Fixed::from_int(j) * t.rack_step;
}

void estimate_into(const CornerTables& t, Fixed travel, Fixed rack, Estimate& e) {
  const Cell ct =
      locate(travel, t.domain.travel_min, t.domain.travel_max, t.inv_travel_step, kTravelIntervals);
  Cell cr = {0, 0, false, Fixed()};  // not steered: every row alike, any weights give the row
  if (t.domain.steered)
    cr = locate(rack, t.domain.rack_min, t.domain.rack_max, t.inv_rack_step, kRackIntervals);
  e.travel_clamped = ct.clamped;
  e.rack_clamped = cr.clamped;
  Kernel k;
  bicubic_kernel(bspline(ct.fraction), bspline(cr.fraction), k);
  for (int q = 0; q < kQuantities; ++q) {
    const int64_t sum = patch_sum(&t.coefficients[q][cr.index][ct.index], k);  // Q46
    e.value[q] = Fixed::from_raw(round_shift(sum, kSumBits - Fixed::kFractionBits));
  }
}

Fixed wheel_travel(const CornerTables& t, Fixed reading, Fixed rack, bool& clamped) {
  clamped = false;
  if (t.domain.input != TravelInput::damper) return reading;
  const DamperTable& d = t.damper;
  const Cell cl = locate(reading, d.length_min, d.length_max, d.inv_length_step, kDamperIntervals);
  Cell cr = {0, 0, false, Fixed()};
  if (t.domain.steered)
    cr = locate(rack, t.domain.rack_min, t.domain.rack_max, d.inv_rack_step, kDamperRackIntervals);
  clamped = cl.clamped;
  // One quantity: along the length first, each of the four rows rounded to
  // Q16 (half an LSB, 8e-6 mm of travel, a row), then across them; no
  // kernel to form.
  const Weights wl = bspline(cl.fraction), wr = bspline(cr.fraction);
  int64_t sum = 0;  // Q46
  for (int j = 0; j < 4; ++j) {
    const int32_t* c = &d.coefficients[cr.index + j][cl.index];
    const int64_t row = int64_t{c[0]} * wl.w[0] + int64_t{c[1]} * wl.w[1] +
                        int64_t{c[2]} * wl.w[2] + int64_t{c[3]} * wl.w[3];
    sum += round_shift(row, kWeightBits) * wr.w[j];
  }
  return Fixed::from_raw(round_shift(sum, kSumBits - Fixed::kFractionBits));
}

void estimate_reading_into(const CornerTables& t, Fixed reading, Fixed rack, Estimate& e) {
  if (t.domain.input !=
      TravelInput::damper) {  // the reading is the travel: the frame path as before
    estimate_into(t, reading, rack, e);
    return;
  }
  bool clamped = false;
  const Fixed travel = wheel_travel(t, reading, rack, clamped);
  estimate_into(t, travel, rack, e);
  e.travel_clamped = e.travel_clamped || clamped;
}

LinePoint spline_point(const int32_t* c, int cell, uint32_t f) {
  // The weights' derivatives, Q30: -g^2/2, 3f^2/2 - 2f, the rest, f^2/2.
  const Weights w = bspline(f);
  const int32_t f2 = static_cast<int32_t>(product_q30(f, f));
  const int32_t g2 = static_cast<int32_t>(product_q30(kWeightOne - f, kWeightOne - f));
  const int32_t d0 = -(g2 / 2), d3 = f2 / 2;
  // In [-2/3, 0]; 2 f alone may reach 2^31.
  const int32_t d1 = static_cast<int32_t>(int64_t{f2} + f2 / 2 - 2 * int64_t{f});
  const int32_t d[4] = {d0, d1, -(d0 + d1 + d3), d3};
  int64_t value = 0, slope = 0;  // Q46
  for (int m = 0; m < 4; ++m) {
    value += int64_t{c[cell + m]} * w.w[m];
    slope += int64_t{c[cell + m]} * d[m];
  }
  const int s = kSumBits - Fixed::kFractionBits;
  return {Fixed::from_raw(round_shift(value, s)), Fixed::from_raw(round_shift(slope, s))};
}

void contact_point(const CornerTables& t, Fixed& travel, Fixed rack, Vec3<Fixed>& xyz) {
  const Domain& d = t.domain;
  // Every other node: twice the step, half the inverse.
  const Cell ct =
      locate(travel, d.travel_min, d.travel_max, half_of(t.inv_travel_step), kContactIntervals);
  Cell cr = {0, 0, false, Fixed()};  // a rear corner: row 0, weight 0 on row 1
  if (d.steered)
    cr = locate(rack, d.rack_min, d.rack_max, half_of(t.inv_rack_step), kContactRackIntervals);
  // Bilinear weights of the cell's four nodes, Q30, summing to one.
  const uint32_t ft = ct.fraction, fr = cr.fraction;
  const int32_t w11 = static_cast<int32_t>(product_q30(ft, fr));
  const int32_t w10 = static_cast<int32_t>(ft) - w11;  // next travel node, this rack row
  const int32_t w01 = static_cast<int32_t>(fr) - w11;
  const int32_t w00 = static_cast<int32_t>(kWeightOne) - w10 - w01 - w11;
  const int i = ct.index, j = cr.index;
  const int jn = d.steered ? j + 1 : j;  // a rear corner: fr = 0, row j alone
  Fixed* const v[3] = {&xyz.x, &xyz.y, &xyz.z};
  for (int q = 0; q < 3; ++q) {
    const int16_t(&n)[kContactRackNodes][kContactNodes] = t.contact.node[q];
    // Q7 x Q30 = Q37, |sum| < 2^15 x 2^30, rounded once to Q24; y with the
    // (clamped) travel added back, |travel| <= kMaxDomainMm: no overflow.
    constexpr int kDrop = kContactFractionBits + kWeightBits - Fixed::kFractionBits;
    const int64_t sum = int64_t{n[j][i]} * w00 + int64_t{n[j][i + 1]} * w10 +
                        int64_t{n[jn][i]} * w01 + int64_t{n[jn][i + 1]} * w11 +
                        (q == 1 ? ct.x.raw() * (int64_t{1} << kDrop) : 0);
    *v[q] = Fixed::from_raw(round_shift(sum, kDrop));
  }
  travel = ct.x;
}

Estimate estimate(const CornerTables& t, Fixed travel, Fixed rack) {
  Estimate e;  // every member is set by estimate_into
  estimate_into(t, travel, rack, e);
  return e;
}

}  // namespace kingpin::tables
