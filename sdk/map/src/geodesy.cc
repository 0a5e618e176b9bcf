#include "urbanmvs/map/geodesy.h"

#include <cmath>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::map {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// WGS84.
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kK0 = 0.9996;
constexpr double kFalseEasting = 500000.0;
constexpr double kFalseNorthingSouth = 10000000.0;

// Constants of Krueger's series (Karney 2011, eqs. 14, 35, 36), to n^6.
struct Series {
  double e;  // first eccentricity
  double A;  // rectifying radius
  double alpha[7];
  double beta[7];
};

Series MakeSeries() {
  Series s{};
  const double n = kF / (2.0 - kF);
  const double n2 = n * n, n3 = n2 * n, n4 = n3 * n, n5 = n4 * n, n6 = n5 * n;
  s.e = std::sqrt(kF * (2.0 - kF));
  s.A = kA / (1.0 + n) * (1.0 + n2 / 4.0 + n4 / 64.0 + n6 / 256.0);
  s.alpha[1] =
      n / 2 - 2 * n2 / 3 + 5 * n3 / 16 + 41 * n4 / 180 - 127 * n5 / 288 + 7891 * n6 / 37800;
  s.alpha[2] =
      13 * n2 / 48 - 3 * n3 / 5 + 557 * n4 / 1440 + 281 * n5 / 630 - 1983433 * n6 / 1935360;
  s.alpha[3] = 61 * n3 / 240 - 103 * n4 / 140 + 15061 * n5 / 26880 + 167603 * n6 / 181440;
  s.alpha[4] = 49561 * n4 / 161280 - 179 * n5 / 168 + 6601661 * n6 / 7257600;
  s.alpha[5] = 34729 * n5 / 80640 - 3418889 * n6 / 1995840;
  s.alpha[6] = 212378941 * n6 / 319334400;
  s.beta[1] = n / 2 - 2 * n2 / 3 + 37 * n3 / 96 - n4 / 360 - 81 * n5 / 512 + 96199 * n6 / 604800;
  s.beta[2] = n2 / 48 + n3 / 15 - 437 * n4 / 1440 + 46 * n5 / 105 - 1118711 * n6 / 3870720;
  s.beta[3] = 17 * n3 / 480 - 37 * n4 / 840 - 209 * n5 / 4480 + 5569 * n6 / 90720;
  s.beta[4] = 4397 * n4 / 161280 - 11 * n5 / 504 - 830251 * n6 / 7257600;
  s.beta[5] = 4583 * n5 / 161280 - 108847 * n6 / 3991680;
  s.beta[6] = 20648693 * n6 / 638668800;
  return s;
}

const Series& S() {
  static const Series s = MakeSeries();
  return s;
}

// tau' = tan(conformal latitude) from tau = tan(latitude) (Karney 2011, eq. 7).
double TauPrime(double tau, double e) {
  const double sigma = std::sinh(e * std::atanh(e * tau / std::hypot(1.0, tau)));
  return tau * std::hypot(1.0, sigma) - sigma * std::hypot(1.0, tau);
}

double CentralMeridian(int zone) { return (zone - 1) * 6.0 - 180.0 + 3.0; }

}  // namespace

int UtmZone(double longitude_deg) {
  double lon = std::fmod(longitude_deg + 180.0, 360.0);
  if (lon < 0) lon += 360.0;
  const int zone = static_cast<int>(std::floor(lon / 6.0)) + 1;
  return zone > 60 ? 60 : zone;
}

UtmCoordinate LatLonToUtm(double latitude_deg, double longitude_deg, int zone) {
  if (!std::isfinite(latitude_deg) || !std::isfinite(longitude_deg)) {
    throw InputError("UTM", StrCat("latitude/longitude is not finite (", latitude_deg, ", ",
                                   longitude_deg, ")"));
  }
  if (latitude_deg < -80.0 || latitude_deg > 84.0) {
    throw InputError("UTM", StrCat("latitude ", latitude_deg, " is outside [-80, 84]"));
  }
  if (zone == 0) zone = UtmZone(longitude_deg);
  if (zone < 1 || zone > 60) throw InputError("UTM", StrCat("zone ", zone, " is not in 1..60"));
  const Series& s = S();
  double dlon = std::remainder(longitude_deg - CentralMeridian(zone), 360.0);
  const double phi = latitude_deg * kDeg, lambda = dlon * kDeg;
  const double tau = std::tan(phi);
  const double taup = TauPrime(tau, s.e);
  const double cos_l = std::cos(lambda), sin_l = std::sin(lambda);
  const double xip = std::atan2(taup, cos_l);
  const double etap = std::asinh(sin_l / std::hypot(taup, cos_l));
  double xi = xip, eta = etap, p = 1.0, q = 0.0;
  for (int j = 1; j <= 6; ++j) {
    const double a = s.alpha[j];
    xi += a * std::sin(2 * j * xip) * std::cosh(2 * j * etap);
    eta += a * std::cos(2 * j * xip) * std::sinh(2 * j * etap);
    p += 2 * j * a * std::cos(2 * j * xip) * std::cosh(2 * j * etap);
    q += 2 * j * a * std::sin(2 * j * xip) * std::sinh(2 * j * etap);
  }
  UtmCoordinate u;
  u.zone = zone;
  u.north = latitude_deg >= 0.0;
  u.easting = kFalseEasting + kK0 * s.A * eta;
  u.northing = kK0 * s.A * xi + (u.north ? 0.0 : kFalseNorthingSouth);
  // Convergence and scale (Karney 2011, eqs. 23-28).
  const double gamma_p = std::atan2(taup * sin_l, std::hypot(1.0, taup) * cos_l);
  const double gamma_pp = std::atan2(q, p);
  u.convergence_deg = (gamma_p + gamma_pp) / kDeg;
  const double sin_phi = std::sin(phi);
  const double k_p = std::sqrt(1.0 - s.e * s.e * sin_phi * sin_phi) * std::hypot(1.0, tau) /
                     std::hypot(taup, cos_l);
  const double k_pp = s.A / kA * std::hypot(p, q);
  u.scale = kK0 * k_p * k_pp;
  return u;
}

GeoPoint UtmToLatLon(int zone, bool north, double easting, double northing) {
  if (zone < 1 || zone > 60) throw InputError("UTM", StrCat("zone ", zone, " is not in 1..60"));
  if (!std::isfinite(easting) || !std::isfinite(northing)) {
    throw InputError("UTM", "easting/northing is not finite");
  }
  const Series& s = S();
  const double xi = (northing - (north ? 0.0 : kFalseNorthingSouth)) / (kK0 * s.A);
  const double eta = (easting - kFalseEasting) / (kK0 * s.A);
  double xip = xi, etap = eta;
  for (int j = 1; j <= 6; ++j) {
    const double b = s.beta[j];
    xip -= b * std::sin(2 * j * xi) * std::cosh(2 * j * eta);
    etap -= b * std::cos(2 * j * xi) * std::sinh(2 * j * eta);
  }
  const double sinh_etap = std::sinh(etap), cos_xip = std::cos(xip);
  const double taup = std::sin(xip) / std::hypot(sinh_etap, cos_xip);
  const double lambda = std::atan2(sinh_etap, cos_xip);
  // tau from tau' by Newton's method (Karney 2011, eqs. 19-21).
  const double e2 = s.e * s.e;
  double tau = taup;
  for (int i = 0; i < 8; ++i) {
    const double taup_i = TauPrime(tau, s.e);
    const double dtau = (taup - taup_i) * (1.0 + (1.0 - e2) * tau * tau) /
                        ((1.0 - e2) * std::hypot(1.0, taup_i) * std::hypot(1.0, tau));
    tau += dtau;
    if (std::abs(dtau) < 1e-15 * std::max(1.0, std::abs(tau))) break;
  }
  GeoPoint g;
  g.latitude = std::atan(tau) / kDeg;
  g.longitude = std::remainder(CentralMeridian(zone) + lambda / kDeg, 360.0);
  return g;
}

Pose UtmGridFromEnu(const GeoPoint& origin) {
  const UtmCoordinate u = LatLonToUtm(origin.latitude, origin.longitude);
  Pose T = Pose::Identity();
  T.linear() =
      Eigen::AngleAxisd(u.convergence_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

}  // namespace urbanmvs::map
