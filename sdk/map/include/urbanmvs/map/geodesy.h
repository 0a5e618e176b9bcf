// WGS84 latitude/longitude <-> UTM, and the map frame of a georeferenced sequence.
//
// The UTM forward and inverse projections are Krueger's series in the third flattening n to the
// sixth order (Karney 2011, "Transverse Mercator with an accuracy of a few nanometers"): far below
// a millimetre inside a zone. Zones are the standard 6-degree ones (no Norway/Svalbard exceptions:
// a map keeps the zone of its origin anyway).
#pragma once

#include <string>

#include "urbanmvs/core/pose.h"

namespace urbanmvs::map {

struct GeoPoint {
  double latitude = 0;   // degrees, WGS84, in [-80, 84] for UTM
  double longitude = 0;  // degrees, WGS84
  double altitude = 0;   // metres above the ellipsoid
};

struct UtmCoordinate {
  int zone = 0;        // 1..60
  bool north = true;   // hemisphere (false: northing has the 10,000 km false northing)
  double easting = 0;  // metres (500 km false easting)
  double northing = 0;
  // Meridian convergence, degrees: the bearing of grid north clockwise from true north
  // (GeographicLib's convention; about (lon - lon0) sin(lat), positive east of the central meridian
  // in the northern hemisphere).
  double convergence_deg = 0;
  double scale = 0;  // point scale factor k (0.9996 on the central meridian)
};

// The standard zone of a longitude (1..60).
int UtmZone(double longitude_deg);
// Projects into `zone` (0 = the standard zone of the point). Throws InputError("UTM", ...) for a
// latitude outside [-80, 84] or a non-finite value.
UtmCoordinate LatLonToUtm(double latitude_deg, double longitude_deg, int zone = 0);
// The inverse; returns latitude/longitude (altitude 0).
GeoPoint UtmToLatLon(int zone, bool north, double easting, double northing);

// Rotation about z from the ENU frame at `origin` to UTM grid axes (x = grid east, y = grid north,
// z = up): R_grid_enu = Rz(convergence), so that true north (0, 1, 0) has the grid bearing
// -convergence.
Pose UtmGridFromEnu(const GeoPoint& origin);

}  // namespace urbanmvs::map
