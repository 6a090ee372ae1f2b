#pragma once
/// @file
/// Unit conversions. The core computes in SI (m, m/s, m/s^2, s); scenario
/// files, logs and tables speak aviation units (nm, kt, ft). Every conversion
/// between the two goes through these constants.

namespace atc::units {

inline constexpr double kMetersPerNm = 1852.0;
inline constexpr double kMetersPerFt = 0.3048;
inline constexpr double kMpsPerKt = 1852.0 / 3600.0;
inline constexpr double kPi = 3.14159265358979323846;

constexpr double nm_to_m(double nm) { return nm * kMetersPerNm; }
constexpr double m_to_nm(double m) { return m / kMetersPerNm; }
constexpr double ft_to_m(double ft) { return ft * kMetersPerFt; }
constexpr double m_to_ft(double m) { return m / kMetersPerFt; }
constexpr double kts_to_mps(double kts) { return kts * kMpsPerKt; }
constexpr double mps_to_kts(double mps) { return mps / kMpsPerKt; }
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace atc::units
