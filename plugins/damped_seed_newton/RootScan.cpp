// The completeness scan of a seed window (RootScan.hpp).
#include "RootScan.hpp"

#include <algorithm>

#include <Eigen/Eigenvalues>

namespace whirl::plugins::seed_newton {

namespace {

constexpr double kMaxStep = 1.10;  // largest ratio of neighbouring scan frequencies
constexpr int kMaxDepth = 6;       // bisections of one scan step

struct Point {
  double nu = 0.0;
  Eigen::VectorXcd lambda;
};

class Scanner {
 public:
  Scanner(const Window& w, ScanResult& out) : w_(w), out_(out) {}

  Point at(const Sample& s) const {
    const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(s.A0, false);
    return Point{s.nu, es.eigenvalues()};
  }
  Point at(double nu) const {
    ++out_.evaluations;
    return at(w_.sample(nu));
  }

  /// Pairs each eigenvalue of a with the nearest unused one of b (greedy, closest pairs first);
  /// `ambiguous` when a pair's distance exceeds half the distance to another candidate on the
  /// other side of the imaginary axis (a swap there would change which branch crosses).
  std::vector<int> match(const Point& a, const Point& b, bool& ambiguous) const {
    const Eigen::Index n = a.lambda.size();
    std::vector<int> to(std::size_t(n), -1);
    std::vector<bool> used(std::size_t(n), false);
    ambiguous = false;
    for (Eigen::Index done = 0; done < n; ++done) {
      double best = std::numeric_limits<double>::infinity();
      Eigen::Index bi = -1, bj = -1;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (to[std::size_t(i)] >= 0) continue;
        for (Eigen::Index j = 0; j < n; ++j)
          if (!used[std::size_t(j)] && std::abs(a.lambda(i) - b.lambda(j)) < best) {
            best = std::abs(a.lambda(i) - b.lambda(j));
            bi = i;
            bj = j;
          }
      }
      to[std::size_t(bi)] = int(bj);
      used[std::size_t(bj)] = true;
      for (Eigen::Index j = 0; j < n; ++j)
        if (j != bj && !used[std::size_t(j)] && 2.0 * best > std::abs(a.lambda(bi) - b.lambda(j)) &&
            (b.lambda(j).real() < 0.0) != (b.lambda(bj).real() < 0.0))
          ambiguous = true;
    }
    return to;
  }

  /// Number of eigenvalues with Re lambda < 0.
  static int negatives(const Point& p) { return int((p.lambda.real().array() < 0.0).count()); }

  /// The k-th smallest Re lambda (0-based) and its eigenvalue: a continuous function of nu even
  /// where branches swap, so two close roots in one step are two order statistics crossing zero.
  static Complex ordered(const Point& p, int k) {
    std::vector<Eigen::Index> idx(std::size_t(p.lambda.size()));
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = Eigen::Index(i);
    std::nth_element(idx.begin(), idx.begin() + k, idx.end(),
                     [&](Eigen::Index x, Eigen::Index y) { return p.lambda(x).real() < p.lambda(y).real(); });
    return p.lambda(idx[std::size_t(k)]);
  }

  /// Scans the step [a, b]: bisected where a crossing could hide or be paired wrongly, else each
  /// order statistic of Re lambda that changes sign is solved.
  void step(const Point& a, const Point& b, int depth) {
    bool ambiguous = false;
    const std::vector<int> to = match(a, b, ambiguous);
    int crossings = 0;
    bool refine = ambiguous;
    for (std::size_t i = 0; i < to.size(); ++i) {
      const Complex la = a.lambda(Eigen::Index(i)), lb = b.lambda(to[i]);
      const bool cross = (la.real() < 0.0) != (lb.real() < 0.0);
      crossings += cross;
      refine = refine || (!cross && std::min(std::fabs(la.real()), std::fabs(lb.real())) < std::abs(lb - la));
    }
    const int na = negatives(a), nb = negatives(b);
    refine = refine || crossings > std::abs(nb - na);  // crossings in both directions in one step
    if (refine && depth < kMaxDepth) {
      const Point m = at(std::sqrt(a.nu * b.nu));
      step(a, m, depth + 1);
      step(m, b, depth + 1);
      return;
    }
    for (int k = std::min(na, nb); k < std::max(na, nb); ++k) solve(a, b, k);
  }

  /// Regula falsi (Illinois) on the k-th smallest Re lambda(nu) over [a, b].
  void solve(const Point& a, const Point& b, int k) {
    double x0 = a.nu, x1 = b.nu;
    Complex l0 = ordered(a, k), l1 = ordered(b, k);
    double f0 = l0.real(), f1 = l1.real();
    const double start = std::min(std::fabs(f0), std::fabs(f1));
    Complex lx = std::fabs(f0) < std::fabs(f1) ? l0 : l1;
    double x = std::fabs(f0) < std::fabs(f1) ? x0 : x1;
    for (int it = 0; it < 40 && std::fabs(x1 - x0) > 1e-10 * x1; ++it) {
      x = x1 - f1 * (x1 - x0) / (f1 - f0);
      if (!(x > std::min(x0, x1) && x < std::max(x0, x1))) x = 0.5 * (x0 + x1);
      lx = ordered(at(x), k);
      const double fx = lx.real();
      if (fx == 0.0) break;
      if ((fx < 0.0) == (f1 < 0.0)) {
        f0 *= 0.5;  // Illinois: the retained end's value halved
      } else {
        x0 = x1, f0 = f1, l0 = l1;
      }
      x1 = x, f1 = fx, l1 = lx;
    }
    if (std::fabs(lx.real()) > start) return;  // the bracket closed on a pole of Z, not a root
    out_.roots.push_back(ScanRoot{x, x * lx.imag()});
  }

  /// The nearest zero of a branch beyond the edge a (inner neighbour b), Re lambda extrapolated
  /// linearly in 1/nu^2 (exact for a mass-spring branch K/nu^2 - M); 0 if none within a factor 10.
  static double beyond(const Point& a, const Point& b, const std::vector<int>& to) {
    double best = 0.0;
    const double xa = 1.0 / (a.nu * a.nu), xb = 1.0 / (b.nu * b.nu);
    for (std::size_t i = 0; i < to.size(); ++i) {
      const double fa = a.lambda(Eigen::Index(i)).real(), fb = b.lambda(to[i]).real();
      if (fa == fb) continue;
      const double x = xa - fa * (xa - xb) / (fa - fb);
      if (!(x > 0.0)) continue;
      const double nu = 1.0 / std::sqrt(x);
      const bool outside = a.nu < b.nu ? (nu < a.nu && nu > 0.1 * a.nu) : (nu > a.nu && nu < 10.0 * a.nu);
      if (outside && (best == 0.0 || std::fabs(nu - a.nu) < std::fabs(best - a.nu))) best = nu;
    }
    return best;
  }

 private:
  const Window& w_;
  ScanResult& out_;
};

}  // namespace

ScanResult scanWindow(const Window& w) {
  ScanResult out;
  Scanner sc(w, out);
  const auto& g = w.grid();
  std::vector<Point> pts;
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (k > 0) {
      const int fill = int(std::ceil(std::log(g[k] / g[k - 1]) / std::log(kMaxStep) - 1e-9));
      for (int j = 1; j < fill; ++j) pts.push_back(sc.at(g[k - 1] * std::pow(g[k] / g[k - 1], double(j) / fill)));
    }
    pts.push_back(sc.at(w.gridSample(k)));
  }
  for (std::size_t k = 1; k < pts.size(); ++k) sc.step(pts[k - 1], pts[k], 0);
  bool amb = false;
  out.below = Scanner::beyond(pts.front(), pts[1], sc.match(pts.front(), pts[1], amb));
  out.above = Scanner::beyond(pts.back(), pts[pts.size() - 2], sc.match(pts.back(), pts[pts.size() - 2], amb));
  std::sort(out.roots.begin(), out.roots.end(), [](const ScanRoot& a, const ScanRoot& b) { return a.nu < b.nu; });
  return out;
}

}  // namespace whirl::plugins::seed_newton
