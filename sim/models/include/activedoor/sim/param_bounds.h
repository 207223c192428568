// The physical range of every number in the plant parameter files (sim/params/*.yaml). A
// value outside is not a door any car has, so the file is refused where it says so instead of
// simulating nonsense (a door of 1e308 kg m^2, a negative mass). Bounds are generous: they
// catch typos and units mixed up, not unusual but real doors. Figures from the thesis'
// tables (B.1-B.5, F.6) and sections as cited.
#pragma once

#include <numbers>

#include "activedoor/config/quantity.h"

namespace activedoor::sim::bounds {

using config::Quantity;
constexpr double kPi = std::numbers::pi;

// --- door body
// Car side doors weigh 15-40 kg (BMW 6 door 26 kg, Tab. B.3; the TLD's heavy door 37 kg,
// Tab. F.6); an armoured door reaches about 100 kg.
constexpr Quantity kDoorMass = Quantity::Positive("kg", 150.0);
// About the hinge at most the heaviest door with all its mass at a door's far edge (1.4 m, the
// hull of door_geometry_bmw6.yaml): 150 kg * (1.4 m)^2 = 294 kg m^2. The BMW 6 door: 14.38.
constexpr Quantity kDoorInertia = Quantity::Positive("kg*m^2", 300.0);
// The same bound about the door's centre (pivotable sliding door, Tab. B.4: 3.2 kg m^2).
constexpr Quantity kDoorCentreInertia = Quantity::In("kg*m^2", 0.0, 300.0);
// Distances from the hinge to a point of the door (COG, handles, the ventilation's centre): a
// car door is at most about 1.5 m long (r_max = 1.1 m at the handle, 4.2.1.2).
constexpr Quantity kDoorLever = Quantity::Positive("m", 2.0);
constexpr Quantity kDoorLeverOrZero = Quantity::In("m", 0.0, 2.0);
// Points in the car frame of Tab. B.1 (hinges, COG, placement): a car is at most about 6 m long
// and 2.5 m wide, so 10 m from the frame's origin is outside any car.
constexpr Quantity kCarPoint = Quantity::In("m", -10.0, 10.0);

// --- angles of a swing door (0 closed, positive opening): it opens less than half a turn and
// a table may start a little behind closed.
constexpr Quantity kDoorAngle = Quantity::In("rad", -0.5, kPi);
constexpr Quantity kOpeningAngle = Quantity::Positive("rad", kPi);

// --- hinge friction, detent, ventilation, packing, end stop (4.2.1.5-4.2.1.9)
// Hinge friction is a few N m (4 +- 2 N m, 4.2.1.10); 100 N m would hold any door on any slope.
constexpr Quantity kFrictionTorque = Quantity::In("N*m", 0.0, 100.0);
// Detent peaks are +-12 N m (4.2.1.6); beyond 100 N m no hand (90 N at 1.1 m, 4.2.1.1) could
// move the door out of a notch.
constexpr Quantity kDetentTorque = Quantity::In("N*m", -100.0, 100.0);
// A door's inner surface is about 1 m^2 (0.9 m^2 assumed).
constexpr Quantity kVentilationArea = Quantity::In("m^2", 0.0, 3.0);
// A slammed door turns at a few rad/s (5 rad/s is the limit of 4.2.2.2).
constexpr Quantity kDoorSpeed = Quantity::In("rad/s", -20.0, 20.0);
// 2 kPa at 5 rad/s closing (Fig. 4.15); 10 kPa, a tenth of an atmosphere, no door pumps.
constexpr Quantity kCabinPressure = Quantity::In("Pa", -1e4, 1e4);
// 300 N m at full compression (about 270 N of seal force at the handle).
constexpr Quantity kPackingTorque = Quantity::In("N*m", 0.0, 2000.0);
constexpr Quantity kPackingExponent = Quantity::In("1", 1.0, 4.0);
constexpr Quantity kPackingSpeedFactor = Quantity::In("s/rad", 0.0, 10.0);
// A rubber stop is 5000 N m/rad; steel against steel stays below 1e6 N m/rad.
constexpr Quantity kStopStiffness = Quantity::In("N*m/rad", 0.0, 1e6);
constexpr Quantity kStopDamping = Quantity::In("N*m*s/rad", 0.0, 1e4);
// k = 1 is the standard model (Eq. (4.8)); studies scale the internal torques by a few.
constexpr Quantity kInternalTorqueScale = Quantity::In("1", 0.0, 10.0);
// Sub-steps below the 1 kHz control step; a coarser one would skip whole control cycles.
constexpr Quantity kMaxSubstep = Quantity::Positive("s", 1e-2);

// --- two-DOF doors (App. B.1.3, B.3.1; Tab. B.4, B.5, F.6)
// The TLD's link A weighs 0.7-3.6 kg and is 0.24-0.45 m long; it has to fit between body and
// door. About its centre a rod of 20 kg and 1 m has 20/12 = 1.7 kg m^2.
constexpr Quantity kLinkMass = Quantity::Positive("kg", 20.0);
constexpr Quantity kLinkLength = Quantity::Positive("m", 1.0);
constexpr Quantity kLinkInertia = Quantity::In("kg*m^2", 0.0, 2.0);
// The PSD's slider carriage weighs 6 kg.
constexpr Quantity kSliderMass = Quantity::Positive("kg", 50.0);
// Joint damping is 0.2-2.5 N m s/rad (rotational) and 1.5 N s/m (slider).
constexpr Quantity kJointDamping = Quantity::In("N*m*s/rad", 0.0, 100.0);
constexpr Quantity kSliderDamping = Quantity::In("N*s/m", 0.0, 1000.0);
// DC drives react in 4-5 ms (Tab. B.4); a second is not a drive.
constexpr Quantity kActuatorTimeConstant = Quantity::In("s", 0.0, 1.0);
// 30 N m per actuator (4.1.5.3), 300 N for the slider; a door drive of 500 N m or 5 kN would
// be a press.
constexpr Quantity kActuatorTorque = Quantity::Positive("N*m", 500.0);
constexpr Quantity kActuatorForce = Quantity::Positive("N", 5000.0);
// End stops: a joint turns less than a full turn either way, a slider travels less than 3 m
// (0.9 m shipped); stiffness and damping as kStop* for the linear stop.
constexpr Quantity kJointStopAngle = Quantity::In("rad", -2.0 * kPi, 2.0 * kPi);
constexpr Quantity kSliderStopPosition = Quantity::In("m", -3.0, 3.0);
constexpr Quantity kSliderStopStiffness = Quantity::In("N/m", 0.0, 1e7);
constexpr Quantity kSliderStopDamping = Quantity::In("N*s/m", 0.0, 1e5);
// Entries of a 2x2 rotation or mirror.
constexpr Quantity kAxisEntry = Quantity::In("1", -1.0, 1.0);

// --- spindle actuator (5.2.2)
// Its joints lie inside the door and on the body: under a metre apart (0.08-0.4 m assumed).
constexpr Quantity kSpindleLink = Quantity::Positive("m", 1.0);
// Motor radians per metre of stroke: 166 assumed; a bare 1 mm pitch gives 6283, 1e5 is beyond
// any geared spindle.
constexpr Quantity kSpindleRatio = Quantity::Positive("rad/m", 1e5);
// Small DC motors: 0.01-1 N m/A.
constexpr Quantity kTorqueConstant = Quantity::Positive("N*m/A", 10.0);
constexpr Quantity kEfficiency = Quantity::Positive("1", 1.0);
// Rod speeds are a few cm/s.
constexpr Quantity kBlendSpeed = Quantity::Positive("m/s", 1.0);
// A 12 V door drive draws tens of amperes (20 A assumed).
constexpr Quantity kCurrentLimit = Quantity::Positive("A", 200.0);
// Motor rotors: 1e-5 to 1e-3 kg m^2 (3e-4 assumed).
constexpr Quantity kRotorInertia = Quantity::In("kg*m^2", 0.0, 1e-2);
// Rod forces are hundreds of N (about 650 N at the current limit).
constexpr Quantity kRodFriction = Quantity::In("N", 0.0, 5000.0);
constexpr Quantity kRodViscousFriction = Quantity::In("N*s/m", 0.0, 1e5);
// A spindle's play is well under a millimetre; a centimetre is a broken drive.
constexpr Quantity kBacklash = Quantity::In("m", 0.0, 0.01);
constexpr Quantity kEncoderCounts = Quantity::Positive("1/rev", 1e5);

// --- semi-active damper (4.2.6): T = 0.01 s, 60 N m braking torque (Fig. 4.27).
constexpr Quantity kDamperTimeConstant = Quantity::In("s", 0.0, 1.0);
constexpr Quantity kDamperTorque = Quantity::Positive("N*m", 500.0);

// --- door geometry (door frame: origin on the hinge axis; App. B.1.1, D.3)
// The hull: a door spans at most about 1.5 m from its hinge axis, its skins less than 1 m.
constexpr Quantity kHullCoordinate = Quantity::In("m", -3.0, 3.0);
constexpr Quantity kSkinOffset = Quantity::In("m", -1.0, 1.0);
// Body boxes bound parts of a car: edges up to its length.
constexpr Quantity kBoxEdge = Quantity::Positive("m", 10.0);
constexpr Quantity kBoxAngle = Quantity::In("deg", -360.0, 360.0);

}  // namespace activedoor::sim::bounds
