// The board's four lines in an image of the table, where nothing says yet where the board is:
// HoughLinesP segments of the line colour's mask, grouped into lines (in undistorted pixels,
// where the lines are straight), the four longest kept, each re-fitted to the mask pixels
// along it, and its ends measured from the area of its pixels near them (maskEnd).
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "calibrate_camera.hpp"

namespace manip::vision_tools::calibrate {
namespace {

struct Group {  // segments along one line, undistorted pixels
  cv::Point2d point, direction;
  double low = 0, high = 0;  // extent along `direction` from `point`
  std::vector<cv::Point2d> ends;
  double length() const { return high - low; }
};

cv::Point2d normal(const cv::Point2d& d) { return {-d.y, d.x}; }

cv::Mat colourMask(const cv::Mat& bgr, const HsvRange& range) {
  cv::Mat hsv, mask;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  const cv::Scalar low(range.low[0], range.low[1], range.low[2]);
  const cv::Scalar high(range.high[0], range.high[1], range.high[2]);
  if (range.low[0] <= range.high[0]) {
    cv::inRange(hsv, low, high, mask);
    return mask;
  }
  // A hue range that wraps through 0 (reds) is two boxes.
  cv::Mat upper;
  cv::inRange(hsv, low, cv::Scalar(179, high[1], high[2]), mask);
  cv::inRange(hsv, cv::Scalar(0, low[1], low[2]), high, upper);
  return mask | upper;
}

// Longest first, each segment joins the first group it lies along (direction within 4 deg,
// both ends within a quarter of the group's pitch, a twelfth of its length), so a thick line's
// parallel segments and a line split by Hough make one group.
std::vector<Group> groupSegments(const std::vector<cv::Point2d>& ends) {
  std::vector<size_t> order;
  for (size_t s = 0; s + 1 < ends.size(); s += 2) order.push_back(s);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return cv::norm(ends[a + 1] - ends[a]) > cv::norm(ends[b + 1] - ends[b]);
  });
  const double cos_gate = std::cos(4.0 * M_PI / 180.0);
  std::vector<Group> groups;
  for (size_t s : order) {
    const cv::Point2d a = ends[s], b = ends[s + 1];
    const double length = cv::norm(b - a);
    if (length < 1e-9) continue;
    Group* home = nullptr;
    for (Group& g : groups) {
      const double tolerance = std::max(3.0, g.length() / 12);
      const cv::Point2d n = normal(g.direction);
      if (std::abs((b - a).dot(g.direction)) / length >= cos_gate &&
          std::abs(n.dot(a - g.point)) <= tolerance && std::abs(n.dot(b - g.point)) <= tolerance) {
        home = &g;
        break;
      }
    }
    if (home == nullptr) home = &groups.emplace_back(Group{a, (b - a) / length, 0, 0, {}});
    for (const cv::Point2d& p : {a, b}) {
      const double t = home->direction.dot(p - home->point);
      home->low = std::min(home->low, t);
      home->high = std::max(home->high, t);
      home->ends.push_back(p);
    }
  }
  std::sort(groups.begin(), groups.end(),
            [](const Group& a, const Group& b) { return a.length() > b.length(); });
  return groups;
}

// Of the positions `along` the line, how many are beyond `inner` (on the `sign` side), and how
// many between `far` and `inner`.
struct Tally {
  size_t beyond = 0, strip = 0;
};
Tally tally(const std::vector<double>& along, double inner, double far, double sign) {
  Tally t;
  for (double a : along) {
    if (sign * (a - inner) > 0)
      ++t.beyond;
    else if (sign * (a - far) >= 0)
      ++t.strip;
  }
  return t;
}

// The undistorted area of the image pixel at undistorted `p`.
double pixelArea(const cv::Point2d& p, const Lens& lens) {
  const cv::Point2d seen = lens.distort({p}).front();
  const auto near = lens.undistort({seen + cv::Point2d(1, 0), seen + cv::Point2d(0, 1)});
  const cv::Point2d u = near[0] - p, v = near[1] - p;
  return std::abs(u.x * v.y - u.y * v.x);
}

// A point between `from` and `to` mid-way across the widest gap between the sorted `along`
// there. Along a line near level or 45 deg the pixels lie in rows; a cut across a row would
// count part of it as a whole row's length.
double cutBetween(const std::vector<double>& along, double from, double to) {
  if (from > to) std::swap(from, to);
  const auto begin = std::lower_bound(along.begin(), along.end(), from);
  const auto end = std::upper_bound(along.begin(), along.end(), to);
  double cut = (from + to) / 2, widest = 0;
  for (auto i = begin; i != end && i + 1 != end; ++i)
    if (*(i + 1) - *i > widest) widest = *(i + 1) - *i, cut = (*i + *(i + 1)) / 2;
  return cut;
}

// Where the line ends beyond its pixel at `extreme` (`sign` +1 towards +direction, -1 the
// other way), from the mask's area rather than that last pixel's centre, so that the answer does
// not depend on how the line lies on the pixel grid: the pixels beyond a cut 3 px in make a
// strip as thick as the line is further in, from 3 px to a quarter of its `length` in (short of
// the crossing line). A mask that a blur or the colour range makes wider or narrower than the
// line is so at its end too: the end moves back by half the difference between the thickness
// seen and the line's own, `width_ratio` of its length. Pixel areas are undistorted ones.
double maskEnd(const std::vector<double>& along, double extreme, double sign, double length,
               double width_ratio, const FoundLine& line, const Lens& lens) {
  if (length / 4 < 8) return extreme + 0.5 * sign;  // too short to measure
  const double inner = cutBetween(along, extreme - 2.25 * sign, extreme - 3.75 * sign);
  const double far =
      cutBetween(along, extreme - (length / 4 - 0.75) * sign, extreme - (length / 4 + 0.75) * sign);
  const Tally t = tally(along, inner, far, sign);
  if (t.strip == 0) return extreme + 0.5 * sign;
  const double strip_area = pixelArea(line.point + line.direction * ((inner + far) / 2), lens);
  const double thickness = static_cast<double>(t.strip) * strip_area / std::abs(inner - far);
  const double end_area = pixelArea(line.point + line.direction * extreme, lens);
  const double end = inner + sign * static_cast<double>(t.beyond) * end_area / thickness;
  return end - sign * (thickness - width_ratio * length) / 2;
}

// The group re-fitted to the mask pixels within the line's width (and the blur) of it; its
// ends are those of the longest run of them without a gap, so that something of the line's
// colour further along it is left out.
FoundLine refine(const Group& group, const std::vector<cv::Point2d>& pixels, double width_ratio,
                 const Lens& lens) {
  cv::Vec4d rough;
  cv::fitLine(group.ends, rough, cv::DIST_L2, 0, 0.01, 0.01);
  cv::Point2d d(rough[0], rough[1]), p(rough[2], rough[3]);
  const double half_width = width_ratio * group.length() + 3.0;
  std::vector<cv::Point2d> band;
  for (const cv::Point2d& q : pixels)
    if (std::abs(normal(d).dot(q - p)) <= half_width) band.push_back(q);
  if (band.size() >= 10) {
    cv::Vec4d fine;
    cv::fitLine(band, fine, cv::DIST_L2, 0, 0.01, 0.01);
    d = {fine[0], fine[1]};
    p = {fine[2], fine[3]};
  }
  std::vector<double> along;
  for (const cv::Point2d& q : band)
    if (std::abs(normal(d).dot(q - p)) <= half_width) along.push_back(d.dot(q - p));
  std::sort(along.begin(), along.end());
  const double gap = std::max(3.0, 0.03 * group.length());
  size_t best_begin = 0, best_end = 0;
  for (size_t begin = 0, i = 1; i <= along.size(); ++i)
    if (i == along.size() || along[i] - along[i - 1] > gap) {
      if (i - begin > best_end - best_begin) best_begin = begin, best_end = i;
      begin = i;
    }
  FoundLine line{p, d, {p, p}};
  if (best_end == best_begin) return line;
  const std::vector<double> run(along.begin() + best_begin, along.begin() + best_end);
  const double low = run.front(), high = run.back(), length = high - low;
  line.ends = {p + d * maskEnd(run, low, -1, length, width_ratio, line, lens),
               p + d * maskEnd(run, high, 1, length, width_ratio, line, lens)};
  return line;
}

double angleBetween(const cv::Point2d& a, const cv::Point2d& b) {  // of undirected lines, rad
  return std::acos(std::min(1.0, std::abs(a.dot(b))));
}

// Where line `a` crosses line `b`, as a fraction along `a` from its first end to its second.
double crossingFraction(const FoundLine& a, const FoundLine& b) {
  const cv::Point2d da = a.ends[1] - a.ends[0], n = normal(b.direction);
  const double denominator = n.dot(da);
  if (std::abs(denominator) < 1e-12) return -1;
  return n.dot(b.point - a.ends[0]) / denominator;
}

// Orders `lines` as two pairs of roughly parallel lines, and checks that they make a '#':
// each line of one pair crosses both of the other inside its ends.
std::array<FoundLine, 4> pairUp(const std::array<FoundLine, 4>& lines) {
  const int pairings[3][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}};
  int best = 0;
  double best_cost = 1e9;
  for (int k = 0; k < 3; ++k) {
    const auto& q = pairings[k];
    const double cost = angleBetween(lines[q[0]].direction, lines[q[1]].direction) +
                        angleBetween(lines[q[2]].direction, lines[q[3]].direction);
    if (cost < best_cost) best_cost = cost, best = k;
  }
  std::array<FoundLine, 4> paired;
  for (int k = 0; k < 4; ++k) paired[k] = lines[pairings[best][k]];
  const double degrees = 180.0 / M_PI;
  const double within0 = angleBetween(paired[0].direction, paired[1].direction) * degrees;
  const double within1 = angleBetween(paired[2].direction, paired[3].direction) * degrees;
  const double across = angleBetween(paired[0].direction, paired[2].direction) * degrees;
  bool crossing = true;
  for (int a = 0; a < 4; ++a)
    for (int b : a < 2 ? std::array<int, 2>{2, 3} : std::array<int, 2>{0, 1}) {
      const double f = crossingFraction(paired[a], paired[b]);
      crossing = crossing && f > 0.05 && f < 0.95;
    }
  if (within0 > 25 || within1 > 25 || across < 30 || !crossing)
    unusable(cv::format(
        "--board-image: the four longest lines of the line colour do not make the board's '#' "
        "(angles within the pairs %.0f and %.0f deg, between them %.0f deg, %s); give "
        "--line-ends",
        within0, within1, across, crossing ? "crossing" : "not all crossing"));
  return paired;
}

}  // namespace

std::array<FoundLine, 4> findBoardLines(const cv::Mat& bgr, const HsvRange& colour,
                                        double width_ratio, const Lens& lens) {
  const cv::Mat mask = colourMask(bgr, colour);
  const int side = std::min(bgr.cols, bgr.rows);
  const int min_length = std::max(15, side / 25);
  std::vector<cv::Vec4i> segments;
  cv::HoughLinesP(mask, segments, 1, CV_PI / 360, min_length / 2, min_length,
                  std::max(3, side / 100));
  std::vector<cv::Point2d> ends;
  for (const cv::Vec4i& s : segments) {
    ends.emplace_back(s[0], s[1]);
    ends.emplace_back(s[2], s[3]);
  }
  const std::vector<Group> groups = groupSegments(lens.undistort(ends));
  // The board's lines are about equally long; shorter ones are something else.
  size_t long_ones = 0;
  while (long_ones < groups.size() && groups[long_ones].length() >= 0.5 * groups[0].length())
    ++long_ones;
  if (long_ones < 4)
    unusable("--board-image: found " + std::to_string(long_ones) +
             " line(s) in the line colour (the template's colours 'lines'), not the board's 4" +
             (groups.size() > long_ones ? " (and shorter ones)" : std::string()) +
             "; check the colour range, or give --line-ends");

  std::vector<cv::Point> on;
  cv::findNonZero(mask, on);
  std::vector<cv::Point2d> pixels(on.begin(), on.end());
  pixels = lens.undistort(pixels);
  std::array<FoundLine, 4> lines;
  for (int k = 0; k < 4; ++k) lines[k] = refine(groups[k], pixels, width_ratio, lens);
  return pairUp(lines);
}

}  // namespace manip::vision_tools::calibrate
