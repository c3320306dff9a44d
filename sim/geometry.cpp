#include "sim/geometry.h"

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <limits>

namespace cohabit::sim {

std::string format_number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string to_string(Vec2 a) { return "(" + format_number(a.x) + ", " + format_number(a.y) + ")"; }

Vec2 closest_point_on_segment(Vec2 p, const Segment& s) noexcept {
  const Vec2 d = s.b - s.a;
  const double len2 = dot(d, d);
  if (len2 <= 0.0) return s.a;
  return s.a + d * std::clamp(dot(p - s.a, d) / len2, 0.0, 1.0);
}

double distance_to_segment(Vec2 p, const Segment& s) noexcept { return distance(p, closest_point_on_segment(p, s)); }

bool segments_cross(const Segment& s, const Segment& t) noexcept {
  const Vec2 ds = s.b - s.a;
  const Vec2 dt = t.b - t.a;
  const double o1 = cross(ds, t.a - s.a);
  const double o2 = cross(ds, t.b - s.a);
  const double o3 = cross(dt, s.a - t.a);
  const double o4 = cross(dt, s.b - t.a);
  const bool t_straddles_s = (o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0);
  const bool s_straddles_t = (o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0);
  return t_straddles_s && s_straddles_t;
}

bool segments_intersect(const Segment& s, const Segment& t, double tol) noexcept {
  if (distance_to_segment(s.a, t) <= tol || distance_to_segment(s.b, t) <= tol ||
      distance_to_segment(t.a, s) <= tol || distance_to_segment(t.b, s) <= tol) {
    return true;
  }
  return segments_cross(s, t);
}

double area(const Rect& r) noexcept {
  const double w = r.x1 - r.x0;
  const double h = r.y1 - r.y0;
  return (w > 0.0 && h > 0.0) ? w * h : 0.0;
}

double intersection_area(const Rect& a, const Rect& b) noexcept {
  return area(Rect{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1),
                   std::min(a.y1, b.y1)});
}

Polygon polygon_from_rect(const Rect& r) {
  return Polygon{{{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}}};
}

std::optional<Rect> as_rect(const Polygon& p) {
  if (p.vertices.size() != 4) return std::nullopt;
  Rect r{p.vertices[0].x, p.vertices[0].y, p.vertices[0].x, p.vertices[0].y};
  for (const Vec2& v : p.vertices) {
    r.x0 = std::min(r.x0, v.x);
    r.y0 = std::min(r.y0, v.y);
    r.x1 = std::max(r.x1, v.x);
    r.y1 = std::max(r.y1, v.y);
  }
  if (area(r) <= 0.0) return std::nullopt;
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = i + 1; j < 4; ++j) {
      if (p.vertices[i] == p.vertices[j]) return std::nullopt;
    }
  }
  // Each edge must be horizontal or vertical and each vertex a corner.
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2 a = p.vertices[i];
    const Vec2 b = p.vertices[(i + 1) % 4];
    if (!((a.x == r.x0 || a.x == r.x1) && (a.y == r.y0 || a.y == r.y1))) return std::nullopt;
    if (!((a.x == b.x) != (a.y == b.y))) return std::nullopt;
  }
  return r;
}

std::vector<Segment> edges(const Polygon& p) {
  std::vector<Segment> out;
  const std::size_t n = p.vertices.size();
  if (n < 2) return out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back({p.vertices[i], p.vertices[(i + 1) % n]});
  return out;
}

double signed_area(const Polygon& p) noexcept {
  const std::size_t n = p.vertices.size();
  double twice = 0.0;
  for (std::size_t i = 0; i < n; ++i) twice += cross(p.vertices[i], p.vertices[(i + 1) % n]);
  return twice / 2.0;
}

double area(const Polygon& p) noexcept { return std::abs(signed_area(p)); }

Vec2 centroid(const Polygon& p) noexcept {
  const std::size_t n = p.vertices.size();
  if (n == 0) return {};
  // Relative to the first vertex, for accuracy far from the origin.
  const Vec2 o = p.vertices[0];
  double twice_area = 0.0;
  Vec2 acc;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p.vertices[i] - o;
    const Vec2 b = p.vertices[(i + 1) % n] - o;
    const double c = cross(a, b);
    twice_area += c;
    acc = acc + (a + b) * c;
  }
  if (std::abs(twice_area) <= 1e-12) {
    Vec2 mean;
    for (const Vec2& v : p.vertices) mean = mean + v;
    return mean / static_cast<double>(n);
  }
  return o + acc / (3.0 * twice_area);
}

Vec2 interior_point(const Polygon& p) {
  const Vec2 c = centroid(p);
  if (contains_strictly(p, c)) return c;
  std::vector<double> xs;
  const std::size_t n = p.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p.vertices[i];
    const Vec2 b = p.vertices[(i + 1) % n];
    if ((a.y > c.y) != (b.y > c.y)) xs.push_back(a.x + (c.y - a.y) * (b.x - a.x) / (b.y - a.y));
  }
  std::sort(xs.begin(), xs.end());
  Vec2 best = c;
  double widest = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
    if (xs[i + 1] - xs[i] > widest) {
      widest = xs[i + 1] - xs[i];
      best = {(xs[i] + xs[i + 1]) / 2.0, c.y};
    }
  }
  return best;
}

double distance_to_boundary(const Polygon& p, Vec2 q) noexcept {
  const std::size_t n = p.vertices.size();
  if (n == 0) return std::numeric_limits<double>::infinity();
  double best = distance(q, p.vertices[0]);
  for (std::size_t i = 0; i < n; ++i) {
    best = std::min(best, distance_to_segment(q, {p.vertices[i], p.vertices[(i + 1) % n]}));
  }
  return best;
}

Vec2 clear_of_outline(const Polygon& p, Vec2 q, double clearance) {
  const std::size_t n = p.vertices.size();
  if (n < 3 || !(clearance > 0.0) || !contains_strictly(p, q)) return q;
  // Pushed a hair farther than asked, so that rounding leaves it clear rather than on the line.
  const double want = clearance * (1.0 + 1e-9);
  Vec2 at = q;
  for (int pass = 0; pass < kClearPasses; ++pass) {
    if (contains_strictly(p, at, clearance)) return at;
    // The nearest point of the outline, and the first edge giving it (a fixed order).
    Vec2 nearest = p.vertices[0];
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 c = closest_point_on_segment(at, {p.vertices[i], p.vertices[(i + 1) % n]});
      const double dist = distance(at, c);
      if (dist < best) best = dist, nearest = c;
    }
    const Vec2 away = normalized(at - nearest);
    if (away == Vec2{}) return q;  // on the outline: no side to push to
    at = nearest + away * want;
    if (!contains_strictly(p, at)) return q;
  }
  return contains_strictly(p, at, clearance) ? at : q;
}

namespace {

/// Crossing-number test; the answer for points on the outline is arbitrary.
bool inside_by_crossings(const Polygon& p, Vec2 q) noexcept {
  bool inside = false;
  const std::size_t n = p.vertices.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = p.vertices[i];
    const Vec2 b = p.vertices[j];
    if ((a.y > q.y) != (b.y > q.y)) {
      const double x = a.x + (q.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (q.x < x) inside = !inside;
    }
  }
  return inside;
}


/// distance_to_boundary(p, q) <= tol, decided on squared distances (no square root, the
/// simulator asks this of every room for every body many times a second) and handed to the exact
/// test only when the squared answer is too close to call: the result is always the exact one's.
bool near_boundary(const Polygon& p, Vec2 q, double tol) noexcept {
  if (!(tol >= 0.0)) return distance_to_boundary(p, q) <= tol;
  const std::size_t n = p.vertices.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = q - closest_point_on_segment(q, {p.vertices[i], p.vertices[(i + 1) % n]});
    best = std::min(best, dot(e, e));
  }
  // hypot and sqrt(x^2 + y^2) agree to a few ulps, far inside this margin.
  const double t2 = tol * tol;
  if (best > t2 * (1.0 + 1e-9)) return false;
  if (best < t2 * (1.0 - 1e-9)) return true;
  return distance_to_boundary(p, q) <= tol;
}

}  // namespace

bool contains(const Polygon& p, Vec2 q, double tol) noexcept {
  if (p.vertices.size() < 3) return false;
  if (near_boundary(p, q, tol)) return true;
  return inside_by_crossings(p, q);
}

bool contains_strictly(const Polygon& p, Vec2 q, double tol) noexcept {
  if (p.vertices.size() < 3) return false;
  if (near_boundary(p, q, tol)) return false;
  return inside_by_crossings(p, q);
}

bool is_convex(const Polygon& p) noexcept {
  const std::size_t n = p.vertices.size();
  if (n < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = p.vertices[(i + 1) % n] - p.vertices[i];
    const Vec2 e2 = p.vertices[(i + 2) % n] - p.vertices[(i + 1) % n];
    const double c = cross(e1, e2);
    if (std::abs(c) <= 1e-12 * length(e1) * length(e2)) continue;
    const int s = c > 0.0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return sign != 0;
}

bool is_simple(const Polygon& p) noexcept {
  const std::size_t n = p.vertices.size();
  if (n < 3) return false;
  const std::vector<Segment> e = edges(p);
  for (const Segment& s : e) {
    if (length(s) <= kGeometryEps) return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      if (!adjacent) {
        if (segments_intersect(e[i], e[j])) return false;
        continue;
      }
      // Adjacent edges share one vertex; they must not fold back onto each other.
      const Segment& first = (j == i + 1) ? e[i] : e[j];
      const Segment& second = (j == i + 1) ? e[j] : e[i];
      if (distance_to_segment(first.a, second) <= kGeometryEps ||
          distance_to_segment(second.b, first) <= kGeometryEps) {
        return false;
      }
    }
  }
  return true;
}

double clipped_area(const Polygon& subject, const Polygon& clip) {
  if (subject.vertices.size() < 3 || clip.vertices.size() < 3) return 0.0;
  std::vector<Vec2> out = subject.vertices;
  if (signed_area(subject) < 0.0) std::reverse(out.begin(), out.end());
  std::vector<Vec2> c = clip.vertices;
  if (signed_area(clip) < 0.0) std::reverse(c.begin(), c.end());
  const std::size_t m = c.size();
  for (std::size_t k = 0; k < m && !out.empty(); ++k) {
    const Vec2 a = c[k];
    const Vec2 b = c[(k + 1) % m];
    const auto side = [&](Vec2 q) { return cross(b - a, q - a); };
    std::vector<Vec2> in;
    in.swap(out);
    for (std::size_t i = 0; i < in.size(); ++i) {
      const Vec2 cur = in[i];
      const Vec2 prev = in[(i + in.size() - 1) % in.size()];
      const double sc = side(cur);
      const double sp = side(prev);
      if (sc >= 0.0) {
        if (sp < 0.0) out.push_back(prev + (cur - prev) * (sp / (sp - sc)));
        out.push_back(cur);
      } else if (sp >= 0.0) {
        out.push_back(prev + (cur - prev) * (sp / (sp - sc)));
      }
    }
  }
  return std::max(0.0, signed_area(Polygon{out}));
}

}  // namespace cohabit::sim
