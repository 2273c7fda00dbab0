// Layouts of the world generator (share/worlds/README.md, "Generated worlds").
// Every style is a corridor along x (x in [0, L], y in [0, W] between the wall
// lines; the lab's main aisle has no walls) with two lanes, eastbound
// y_s = (W - 0.4) / 2 and westbound y_n = W - y_s, and places off it:
// rooms south (y < 0) or north (y > W) behind doorways, lobbies (or the lab's
// open zones) at the ends. The paths form one closed tour: out of the start
// place, eastbound to the far end, then westbound with a visit to each place on
// the way back, and into the start place again; it is cut into paths at the
// far end, on the lane between two visits and in the start place, so that each
// path ends on the next one's start pose.
#include <algorithm>

#include "sim/world_generator_internal.h"

namespace vmnav::internal {
namespace {

using Vec2 = Eigen::Vector2d;

/// Ranges of one style, taken from the hand-made world of that style (m).
struct Ranges {
  double wall_h, width_lo, width_hi, r, c, gap_lo, gap_hi, lining, door_h;
  double room_lo, room_hi, depth_lo, depth_hi, band;
  int middles_lo, middles_hi;
  bool lobbies, walls;  ///< lobbies at the ends; corridor walls (not in the lab)
};

Ranges rangesFor(WorldStyle s) {
  switch (s) {
    case WorldStyle::kOffice: return {2.6, 2.2, 2.4, 0.8, 0.8, 1.6, 1.8, 0.05, 2.1, 5.5, 8.5, 4.6, 5.6, 0.5, 1, 2, false, true};
    case WorldStyle::kCorridor: return {2.5, 2.1, 2.4, 0.7, 0.75, 1.4, 1.6, 0.05, 2.1, 5.0, 7.0, 4.5, 5.5, 0.5, 1, 1, true, true};
    case WorldStyle::kLab: return {4.8, 3.0, 3.4, 0.8, 0.85, 0, 0, 0, 0, 0, 0, 5.0, 6.5, 1.0, 1, 2, true, false};
    case WorldStyle::kFlat: return {2.5, 1.55, 1.7, 0.5, 0.5, 0.9, 0.95, 0.025, 2.05, 3.3, 5.2, 3.6, 4.6, 0.45, 1, 2, false, true};
  }
  return {};
}

/// A room of the corridor's sides (x along the corridor, wall lines).
struct Room {
  double x0 = 0, x1 = 0;
  int side = -1;        ///< -1 south, +1 north
  double depth = 0;
  bool visited = false;
  double dx = 0, gap = 0;
  int loop = 1;         ///< the loop runs east (+1) or west (-1) of the doorway
};

struct Visit {
  std::vector<Vec2> pts;
  int cut = -1;  ///< index in pts of the path end inside the place (-1: none)
};

class Layout {
 public:
  Layout(WorldStyle style, GenRng& rng, SceneBuilder& b) : style_(style), st_(rangesFor(style)), rng_(rng), b_(b) {}
  bool build(std::vector<TaughtPath>& paths, std::vector<Place>& places);

 private:
  /// Canonical room frame (room south of y = 0) to world.
  Vec2 world(const Room& rm, double x, double y) const { return rm.side < 0 ? Vec2(x, y) : Vec2(x, W_ - y); }
  double canon(const Room& rm, double lane) const { return rm.side < 0 ? lane : W_ - lane; }
  bool roomVisit(Room& rm, double in_lane, double out_lane, int cut_at, Visit& v, Place& p);
  Visit lobbyVisit(bool east, Place& p);
  void doorway(const Room& rm);
  void shutDoor(double x, int side);
  void walls();
  void lights(const std::vector<Place>& places);

  WorldStyle style_;
  Ranges st_;
  GenRng& rng_;
  SceneBuilder& b_;
  double L_ = 0, W_ = 0, ys_ = 0, yn_ = 0, h_ = 0.05;
  double depth_s_ = 0, depth_n_ = 0;
  std::vector<Room> rooms_;
  struct Lobby { double len = 0, a = 0, b = 0; } lob_[2];  // west, east
};

bool Layout::roomVisit(Room& rm, double in_lane, double out_lane, int cut_at, Visit& v, Place& p) {
  const double c = st_.c, r = st_.r, lh = 0.06;
  const double fx0 = rm.x0 + h_, fx1 = rm.x1 - h_, fy0 = -rm.depth + h_;
  const double band_b = rng_.chance(0.6) ? st_.band : 0.0, band_s = rng_.chance(0.5) ? st_.band : 0.0;
  double yb = mm(fy0 + c + band_b + rng_.uniform(0.0, 0.2), 0.01);
  const double yt = mm(-lh - r - rng_.uniform(0.05, 0.4), 0.01);
  if (yt - yb < 2 * r + 0.2) yb = mm(fy0 + c + 0.01, 0.01);
  if (yt - yb < 2 * r + 0.2) return false;
  const double xf = mm(rm.loop > 0 ? fx1 - c - band_s - rng_.uniform(0.0, 0.3) : fx0 + c + band_s + rng_.uniform(0.0, 0.3), 0.01);
  if (std::abs(xf - rm.dx) < 2 * r + 0.2) return false;
  const double in = canon(rm, in_lane), out = canon(rm, out_lane);
  std::vector<Vec2> c_pts = {{rm.dx, in}, {rm.dx, yb}, {xf, yb}, {xf, yt}, {rm.dx, yt}, {rm.dx, out}};
  if (cut_at == 1) {  // on the way in, inside the room
    c_pts.insert(c_pts.begin() + 1, Vec2(rm.dx, mm((yt + yb) / 2, 0.01)));
    v.cut = 1;
  } else if (cut_at == 2) {  // half-way along the far side of the loop
    c_pts.insert(c_pts.begin() + 2, Vec2(mm((rm.dx + xf) / 2, 0.01), yb));
    v.cut = 2;
  }
  for (const Vec2& q : c_pts) v.pts.push_back(world(rm, q.x(), q.y()));
  p.kind = "room";
  p.side = rm.side;
  const Vec2 a = world(rm, rm.x0, -rm.depth), bb = world(rm, rm.x1, 0);
  p.min = a.cwiseMin(bb);
  p.max = a.cwiseMax(bb);
  for (std::size_t i = 1; i + 1 < c_pts.size(); ++i) p.loop.push_back(world(rm, c_pts[i].x(), c_pts[i].y()));
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s, %.1f m x %.1f m", rm.side < 0 ? "south" : "north", rm.x1 - rm.x0, rm.depth);
  p.name = buf;
  return true;
}

Visit Layout::lobbyVisit(bool east, Place& p) {
  const double c = st_.c, r = st_.r;
  const Lobby& lb = lob_[east ? 1 : 0];
  // Canonical: the east end. The west end is its point reflection about the
  // corridor's centre, which maps the eastbound lane onto the westbound one.
  const double xt = mm(L_ + lb.len - h_ - c - rng_.uniform(0.0, 0.3), 0.01);
  const double xt2 = mm(std::max(L_ + 1.2, xt - 2 * r - rng_.uniform(0.1, 1.2)), 0.01);
  const double yfar = mm(W_ + lb.b - h_ - c - rng_.uniform(0.0, 0.2), 0.01);
  Visit v;
  v.pts = {{mm(L_ - 0.6, 0.01), ys_}, {xt, ys_}, {xt, yfar}, {xt2, yfar}, {xt2, yn_}};
  v.cut = 0;
  auto map = [&](const Vec2& q) { return east ? q : Vec2(L_ - q.x(), W_ - q.y()); };
  for (Vec2& q : v.pts) q = map(q);
  const Vec2 a = map({L_, -lb.a}), bb = map({L_ + lb.len, W_ + lb.b});
  p.min = a.cwiseMin(bb);
  p.max = a.cwiseMax(bb);
  for (std::size_t i = 1; i < v.pts.size(); ++i) p.loop.push_back(v.pts[i]);
  p.kind = style_ == WorldStyle::kLab ? "zone" : "lobby";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s end, %.1f m x %.1f m", east ? "east" : "west", lb.len, lb.a + W_ + lb.b);
  p.name = buf;
  return v;
}

void Layout::doorway(const Room& rm) {
  const double y = rm.side < 0 ? 0.0 : W_;
  const double t = st_.lining, half = rm.gap / 2;
  for (int s : {-1, 1}) b_.box(rm.dx + s * (half - t / 2), y, t, 0.12, st_.door_h, b_.tex.frame, 0.5);
  const double lh = st_.wall_h - st_.door_h;
  for (int f : {-1, 1}) {  // lintel and frame head on both faces
    b_.poster(rm.dx, y + f * (h_ + 0.002), st_.door_h + lh / 2, f > 0 ? 90 : -90, rm.gap, lh, b_.tex.lintel);
    b_.poster(rm.dx, y + f * (h_ + 0.011), st_.door_h + 0.03, f > 0 ? 90 : -90, rm.gap, 0.06, b_.tex.frame);
  }
  GeneratedDoorway d;
  d.center = {rm.dx, y};
  d.normal = {0, 1};
  d.half_width = mm(half - t);
  d.half_depth = 0.06;
  b_.doorways.push_back(d);
}

void Layout::shutDoor(double x, int side) {
  const double y = side < 0 ? 0.0 : W_;
  const double f = side < 0 ? 1.0 : -1.0;  // the corridor face
  const double leaf = style_ == WorldStyle::kFlat ? 0.8 : 0.9;
  b_.poster(x, y + f * (h_ + 0.004), 1.06, f > 0 ? 90 : -90, leaf + 0.1, 2.12, b_.tex.frame);
  b_.poster(x, y + f * (h_ + 0.007), 1.03, f > 0 ? 90 : -90, leaf, 2.06, b_.tex.door);
  b_.poster(x + 0.36 * f, y + f * (h_ + 0.01), 1.0, f > 0 ? 90 : -90, 0.14, 0.03, b_.tex.handle);
}

void Layout::walls() {
  const std::string& paint = b_.tex.paint;
  // Corridor walls with the doorways' gaps.
  for (int side : {-1, 1}) {
    const double y = side < 0 ? 0.0 : W_;
    std::vector<std::pair<double, double>> gaps;
    for (const Room& rm : rooms_)
      if (rm.side == side && rm.visited) gaps.push_back({rm.dx - rm.gap / 2, rm.dx + rm.gap / 2});
    std::sort(gaps.begin(), gaps.end());
    double x = 0.0;
    if (st_.walls) {
      for (const auto& g : gaps) {
        b_.wall(x, y, g.first, y, paint);
        x = g.second;
      }
      b_.wall(x, y, L_, y, paint);
    }
  }
  if (st_.lobbies && style_ != WorldStyle::kLab) {
    for (int e = 0; e < 2; ++e) {
      const Lobby& lb = lob_[e];
      auto map = [&](double x, double y) { return e == 1 ? Vec2(x, y) : Vec2(L_ - x, W_ - y); };
      std::vector<Vec2> c = {map(L_, st_.walls ? 0 : -depth_s_), map(L_, -lb.a), map(L_ + lb.len, -lb.a),
                             map(L_ + lb.len, W_ + lb.b), map(L_, W_ + lb.b), map(L_, st_.walls ? W_ : W_ + depth_n_)};
      for (std::size_t i = 0; i + 1 < c.size(); ++i)
        b_.wall(c[i].x(), c[i].y(), c[i + 1].x(), c[i + 1].y(), i == 2 && e == 1 ? b_.tex.accent : paint);
    }
  }
  if (style_ == WorldStyle::kLab) {  // the hall's long walls
    const double x0 = -lob_[0].len, x1 = L_ + lob_[1].len, y0 = -depth_s_, y1 = W_ + depth_n_;
    b_.wall(x0, y0, x1, y0, paint);
    b_.wall(x1, y0, x1, y1, paint);
    b_.wall(x1, y1, x0, y1, b_.tex.accent);
    b_.wall(x0, y1, x0, y0, paint);
    return;
  }
  // Rooms: the visited ones are closed by their own walls; in the office and the
  // flat the sides are full rows of rooms between two outer walls.
  const bool rows = !st_.lobbies;
  for (const Room& rm : rooms_) {
    if (!rm.visited && !rows) continue;
    const double yw = rm.side < 0 ? 0.0 : W_, yb = rm.side < 0 ? -rm.depth : W_ + rm.depth;
    const bool accent = rm.visited && rng_.chance(0.3);
    b_.wall(rm.x0, yb, rm.x1, yb, accent ? b_.tex.accent : paint);
    const bool first = rows ? rm.x0 < 1e-9 : true;
    if (first) b_.wall(rm.x0, yw, rm.x0, yb, paint);
    b_.wall(rm.x1, yw, rm.x1, yb, paint);
  }
  if (rows) {
    b_.wall(0, 0, 0, W_, paint);
    b_.wall(L_, 0, L_, W_, paint);
  }
}

void Layout::lights(const std::vector<Place>& places) {
  const bool flat = style_ == WorldStyle::kFlat, lab = style_ == WorldStyle::kLab;
  const double z = lab ? st_.wall_h - 0.4 : st_.wall_h - (flat ? 0.2 : 0.3);
  const double inten = lab ? 0.4 : flat ? 0.3 : 0.55, range = lab ? 4.5 : flat ? 2.0 : 2.5;
  const double step = lab ? 6.5 : flat ? 4.5 : rng_.uniform(4.0, 5.0);
  const int n = std::max(1, static_cast<int>(std::round(L_ / step)));
  for (int i = 0; i < n; ++i) b_.light(L_ * (i + 0.5) / n, W_ / 2, z, inten, range);
  for (const Place& p : places) {
    if (p.dim) continue;
    const Vec2 size = p.max - p.min;
    const double cell = lab ? 6.5 : flat ? 3.5 : 4.0;
    const int nx = std::max(1, static_cast<int>(std::round(size.x() / cell)));
    const int ny = std::max(1, static_cast<int>(std::round(size.y() / cell)));
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        b_.light(p.min.x() + size.x() * (i + 0.5) / nx, p.min.y() + size.y() * (j + 0.5) / ny, z,
                 lab ? 0.4 : flat ? 0.35 : 0.6, lab ? 4.5 : 2.5);
  }
  b_.world.ambient = lab ? 0.3 : flat ? 0.4 : style_ == WorldStyle::kCorridor ? 0.3 : 0.25;
}

bool Layout::build(std::vector<TaughtPath>& paths, std::vector<Place>& places) {
  const double r = st_.r, c = st_.c;
  b_.wall_height = st_.wall_h;
  W_ = rng_.stepped(st_.width_lo, st_.width_hi, 0.05);
  ys_ = mm((W_ - 0.4) / 2, 0.005);
  yn_ = mm(W_ - ys_, 0.005);
  depth_s_ = rng_.stepped(st_.depth_lo, st_.depth_hi, 0.1);
  depth_n_ = rng_.stepped(st_.depth_lo, st_.depth_hi, 0.1);
  const int middles = rng_.integer(st_.middles_lo, st_.middles_hi);
  std::vector<Visit> visits;  // start place, far end, then the places on the way back
  if (st_.lobbies) {
    L_ = style_ == WorldStyle::kLab ? rng_.stepped(16.0, 22.0, 0.5) : rng_.stepped(30.0, 36.0, 1.0);
    for (Lobby& lb : lob_) {
      lb.len = rng_.stepped(style_ == WorldStyle::kLab ? 5.0 : 4.5, 6.0, 0.1);
      lb.a = style_ == WorldStyle::kLab ? depth_s_ : rng_.stepped(1.0, 2.0, 0.1);
      lb.b = style_ == WorldStyle::kLab ? depth_n_ : rng_.stepped(1.8, 2.4, 0.1);
    }
  } else {
    double x = 0.0;
    for (int side : {-1, 1}) {
      x = 0.0;
      const double target = style_ == WorldStyle::kFlat ? 8.0 : 16.0;
      while (side < 0 ? x < target : x < L_ - 1e-9) {
        Room rm;
        rm.side = side;
        rm.depth = side < 0 ? depth_s_ : depth_n_;
        rm.x0 = x;
        rm.x1 = x = x + rng_.stepped(st_.room_lo, st_.room_hi, 0.1);
        if (side > 0 && rm.x1 > L_ - st_.room_lo * 0.6) rm.x1 = x = L_;
        rooms_.push_back(rm);
      }
      if (side < 0) L_ = x;
    }
  }
  // Visited rooms: the start room first (west), the far room last (east), the
  // others between them in between (corridor and lab: none at the ends).
  auto drawDoor = [&](Room& rm) {
    rm.gap = rng_.stepped(st_.gap_lo, st_.gap_hi, 0.05);
    rm.loop = rng_.chance(0.5) ? 1 : -1;
    const double off = std::max(c, rm.gap / 2 + 0.2) + h_ + rng_.uniform(0.0, 0.5);
    rm.dx = mm(rm.loop > 0 ? rm.x0 + off : rm.x1 - off, 0.01);
  };
  std::vector<int> order;  // indices into rooms_ of the visited rooms, west to east
  if (!st_.lobbies) {
    int first = 0, last = -1;
    for (int i = 0; i < static_cast<int>(rooms_.size()); ++i)
      if (rooms_[static_cast<std::size_t>(i)].x1 >= L_ - 1e-9 && (last < 0 || rng_.chance(0.5))) last = i;
    order = {first, last};
  } else if (style_ == WorldStyle::kCorridor) {
    for (int i = 0; i < middles; ++i) {
      Room rm;
      rm.side = rng_.chance(0.5) ? -1 : 1;
      rm.depth = rm.side < 0 ? depth_s_ : depth_n_;
      rm.x0 = rng_.stepped(L_ * (0.15 + 0.45 * i), L_ * (0.35 + 0.45 * i), 0.5);
      rm.x1 = rm.x0 + rng_.stepped(st_.room_lo, st_.room_hi, 0.1);
      rooms_.push_back(rm);
    }
  }
  for (int& i : order) {
    rooms_[static_cast<std::size_t>(i)].visited = true;
    drawDoor(rooms_[static_cast<std::size_t>(i)]);
  }
  std::vector<int> mids;
  if (style_ != WorldStyle::kLab) {
    std::vector<int> cand;
    for (int i = 0; i < static_cast<int>(rooms_.size()); ++i)
      if (!rooms_[static_cast<std::size_t>(i)].visited) cand.push_back(i);
    for (std::size_t k = 0; k < cand.size() && static_cast<int>(mids.size()) < middles; ++k) {
      std::swap(cand[k], cand[k + static_cast<std::size_t>(rng_.integer(0, static_cast<int>(cand.size() - k) - 1))]);
      Room& rm = rooms_[static_cast<std::size_t>(cand[k])];
      drawDoor(rm);
      bool ok = true;
      for (const Room& o : rooms_)
        if (o.visited && std::abs(o.dx - rm.dx) < 2 * r + 0.8) ok = false;
      if (st_.lobbies && (rm.dx < 2 * r + 1.0 || rm.dx > L_ - 2 * r - 1.0)) ok = false;
      if (!st_.lobbies && (rm.dx < rooms_[static_cast<std::size_t>(order[0])].dx ||
                           rm.dx > rooms_[static_cast<std::size_t>(order[1])].dx))
        ok = false;
      if (!ok) continue;
      rm.visited = true;
      mids.push_back(cand[k]);
    }
    if (static_cast<int>(mids.size()) < st_.middles_lo) return false;
    std::sort(mids.begin(), mids.end(), [&](int a, int b2) {
      return rooms_[static_cast<std::size_t>(a)].dx > rooms_[static_cast<std::size_t>(b2)].dx;
    });
  }
  // Visits.
  places.clear();
  Place p0, p1;
  Visit v0, v1;
  if (st_.lobbies) {
    v0 = lobbyVisit(false, p0);
    v1 = lobbyVisit(true, p1);
  } else if (!roomVisit(rooms_[static_cast<std::size_t>(order[0])], yn_, ys_, 2, v0, p0) ||
             !roomVisit(rooms_[static_cast<std::size_t>(order[1])], ys_, yn_, 1, v1, p1)) {
    return false;
  }
  p0.role = 0;
  p1.role = 1;
  places.push_back(p0);
  places.push_back(p1);
  visits = {v0, v1};
  if (style_ == WorldStyle::kLab) {  // the lab's bench zone, north of the aisle: a detour round the island
    const double x1 = mm(rng_.uniform(L_ * 0.55, L_ * 0.75), 0.01);
    const double x2 = mm(x1 - rng_.uniform(4.5, 6.5), 0.01);
    const double yt = mm(W_ + depth_n_ - h_ - c - st_.band - rng_.uniform(0.0, 0.3), 0.01);
    if (x2 < 2 * r + 1.0 || yt - yn_ < 2 * c + 1.0) return false;
    Visit v;
    v.pts = {{x1, yn_}, {x1, yt}, {x2, yt}, {x2, yn_}};
    Place p;
    p.kind = "zone";
    p.side = 1;
    p.role = 2;
    p.min = {x2 - 2.0, W_};
    p.max = {x1 + 2.0, W_ + depth_n_};
    p.loop = {v.pts[1], v.pts[2]};
    p.name = "bench zone, north";
    places.push_back(p);
    visits.push_back(v);
  }
  for (int i : mids) {
    Visit v;
    Place p;
    if (!roomVisit(rooms_[static_cast<std::size_t>(i)], yn_, yn_, 0, v, p)) return false;
    p.role = 2;
    places.push_back(p);
    visits.push_back(v);
  }
  // A dim place (office: one of the rooms visited on the way, sometimes).
  if (style_ == WorldStyle::kOffice && places.size() > 2 && rng_.chance(0.6))
    places[static_cast<std::size_t>(rng_.integer(1, static_cast<int>(places.size()) - 1))].dim = true;
  // The tour, and its cuts.
  std::vector<Vec2> tour(visits[0].pts.begin() + visits[0].cut, visits[0].pts.end());
  std::vector<std::size_t> cuts = {0};
  tour.insert(tour.end(), visits[1].pts.begin(), visits[1].pts.end());
  cuts.push_back(tour.size() - visits[1].pts.size() + static_cast<std::size_t>(visits[1].cut));
  for (std::size_t k = 2; k <= visits.size(); ++k) {
    const Visit& next = k < visits.size() ? visits[k] : visits[0];
    if (tour.back().x() - next.pts.front().x() < 2 * r + 0.6) return false;  // westbound, room for the cut
    tour.push_back(laneCut(tour.back(), next.pts.front()));
    cuts.push_back(tour.size() - 1);
    if (k < visits.size()) tour.insert(tour.end(), next.pts.begin(), next.pts.end());
  }
  tour.insert(tour.end(), visits[0].pts.begin(), visits[0].pts.begin() + visits[0].cut + 1);
  cuts.push_back(tour.size() - 1);
  paths = splitTour(tour, cuts, r);
  // Structure: walls, doorways, shut doors, lights.
  walls();
  for (const Room& rm : rooms_)
    if (rm.visited) doorway(rm);
  if (style_ == WorldStyle::kCorridor) {  // identical doors every 4 m a side, staggered by 2 m
    const double x0 = rng_.stepped(2.0, 3.5, 0.5);
    for (int side : {-1, 1})
      for (double x = x0 + (side > 0 ? 2.0 : 0.0); x < L_ - 1.5; x += 4.0) {
        bool clear = true;
        for (const Room& rm : rooms_)
          if (rm.side == side && (x > rm.x0 - 0.7 && x < rm.x1 + 0.7)) clear = false;
        if (clear) shutDoor(x, side);
      }
  } else if (!st_.lobbies) {
    for (const Room& rm : rooms_)
      if (!rm.visited) shutDoor(mm((rm.x0 + rm.x1) / 2, 0.01), rm.side);
  }
  lights(places);
  return true;
}

}  // namespace

bool buildLayout(WorldStyle style, GenRng& rng, SceneBuilder& b, std::vector<TaughtPath>& paths,
                 std::vector<Place>& places) {
  Layout layout(style, rng, b);
  return layout.build(paths, places);
}

}  // namespace vmnav::internal
