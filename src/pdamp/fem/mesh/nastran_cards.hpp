#pragma once
// Nastran bulk data, second stage: one card -> one record, values as written in the file (file
// units; the model builder converts them). Each parse_* function checks what the card alone can
// tell (types, ranges, refused options) and throws InputError in the card/field form; references
// to other cards (nodes, properties, materials, frames) are checked once the deck is read.
//
// Cards and fields (MSC/NX Nastran Quick Reference Guide layout; data field k counted from 0):
//   GRID    ID CP X1 X2 X3 CD PS SEID            GRDSET  - CP - - - CD PS SEID
//   CORD2R/C/S  CID RID A1 A2 A3 B1 B2 B3 / C1 C2 C3
//   CQUAD4  EID PID G1 G2 G3 G4 THETA|MCID ZOFFS / - - TFLAG T1 T2 T3 T4
//   CTRIA3  EID PID G1 G2 G3 THETA|MCID ZOFFS / - - TFLAG T1 T2 T3
//   CBAR    EID PID GA GB X1|G0 X2 X3 OFFT / PA PB W1A W2A W3A W1B W2B W3B    (CBEAM: + SA SB)
//   BAROR/BEAMOR  - PID - - X1|G0 X2 X3 OFFT
//   CROD    EID PID G1 G2                      CONROD  EID G1 G2 MID A J C NSM
//   CELAS1  EID PID G1 C1 G2 C2                CELAS2  EID K G1 C1 G2 C2 GE S
//   CONM2   EID G CID M X1 X2 X3 / I11 I21 I22 I31 I32 I33
//   PSHELL  PID MID1 T MID2 12I/T^3 MID3 TS/T NSM / Z1 Z2 MID4
//   PBAR    PID MID A I1 I2 J NSM / C1..F2 / K1 K2 I12
//   PBARL   PID MID GROUP TYPE / DIM1 DIM2 ... NSM
//   PBEAM   PID MID A I1 I2 I12 J NSM / C1..F2 / [SO X/XB A I1 I2 I12 J NSM / C1..F2]... / K1 K2 ...
//   PROD    PID MID A J C NSM                  PELAS   PID K GE S [PID K GE S]
//   MAT1    MID E G NU RHO A TREF GE / ST SC SS MCSID
//   SPC     SID G1 C1 D1 G2 C2 D2              SPC1    SID C G1 G2 ... (or G1 THRU G2)
//   SPCADD  SID S1 S2 ...                      RBE2    EID GN CM GM1 GM2 ... [ALPHA]
//   RBE3    EID - REFGRID REFC WT1 C1 G1,1 G1,2 ... WT2 C2 G2,1 ... [UM ...] [ALPHA ...]
#include <array>
#include <string>
#include <vector>

#include "pdamp/fem/mesh/nastran_card_view.hpp"

namespace pdamp::fem::mesh::nastran {

struct GridRec {
  long long id = 0;
  Ref cp, cd;  // id 0 = basic; blank fields are marked, GRDSET may fill them
  bool cp_blank = true, cd_blank = true, ps_blank = true;
  Vector3 x = Vector3::Zero();  // in CP, file units (R, theta in degrees, Z for cylindrical)
  ComponentMask ps = 0;         // permanent single-point constraints, in the CD frame
  Origin at;
};

struct GrdsetRec {
  bool present = false;
  Ref cp, cd;
  ComponentMask ps = 0;
  Origin at;
};

struct CordRec {
  long long id = 0;
  char type = 'R';  // R rectangular, C cylindrical, S spherical
  Ref rid;          // 0 = basic
  Vector3 a, b, c;  // origin, a point on z, a point in the x-z plane, in RID coordinates
  Origin at;
};

struct ShellRec {
  long long eid = 0;
  Ref pid;
  std::array<Ref, 4> g{};
  int nodes = 4;
  bool thickness_given = false;  // T1..Tn present
  int tflag = 0;                 // 1: T1..Tn are fractions of the PSHELL thickness
  std::array<double, 4> t{};
  Origin at;
};

enum class Orientation { Default, Vector, Node };

struct BarRec {
  long long eid = 0;
  Ref pid;
  bool pid_blank = false;
  Ref ga, gb;
  Orientation orientation = Orientation::Default;  // Default: from BAROR/BEAMOR
  Vector3 v = Vector3::Zero();  // orientation vector (Orientation::Vector)
  Ref g0;                       // orientation node (Orientation::Node)
  bool vector_in_basic = false;  // OFFT starting with 'B'; otherwise GA's displacement frame
  bool offt_blank = true;
  Origin at;
};

struct OrientRec {  // BAROR / BEAMOR
  bool present = false;
  Ref pid;  // id 0 = none
  Orientation orientation = Orientation::Default;
  Vector3 v = Vector3::Zero();
  Ref g0;
  bool vector_in_basic = false;
  bool offt_blank = true;
  Origin at;
};

struct RodRec {
  long long eid = 0;
  Ref pid;  // CROD
  Ref g1, g2;
  bool inline_section = false;  // CONROD
  Ref mid;
  double area = 0, torsion = 0;
  Origin at;
};

struct ElasRec {
  long long eid = 0;
  bool inline_k = false;  // CELAS2
  double k = 0;
  Ref pid;  // CELAS1
  Ref g1, g2;  // id 0 = ground
  Ref c1, c2;  // id = component 1-6 (0 = none)
  bool damping = false;  // GE given
  Origin at;
};

struct Conm2Rec {
  long long eid = 0;
  Ref g;
  Ref cid;  // id -1: X is the mass centre in basic
  double m = 0;
  Vector3 x = Vector3::Zero();
  std::array<double, 6> inertia{};  // I11 I21 I22 I31 I32 I33
  Origin at;
};

struct PshellRec {
  long long pid = 0;
  Ref mid1, mid2, mid3;
  bool mid2_blank = true, mid3_blank = true;
  double t = 0;
  bool t_blank = true;
  double bending_ratio = 1.0, shear_ratio = 5.0 / 6.0;
  bool shear_ratio_given = false;
  Origin at;
};

// PBAR, PBARL, PBEAM (bar = true) and PROD (bar = false); section values in file units.
struct LinePropRec {
  long long pid = 0;
  Ref mid;
  bool bar = true;
  double area = 0, i1 = 0, i2 = 0, torsion = 0;
  bool shear = false;  // transverse shear flexibility (Timoshenko) with factors k1, k2
  double k1 = 0, k2 = 0;
  std::string shape;  // PBARL TYPE
  Origin at;
};

struct PelasRec {
  long long pid = 0;
  double k = 0;
  bool damping = false;
  Origin at;
};

struct Mat1Rec {
  long long mid = 0;
  double e = 0, g = 0, nu = 0, rho = 0;
  bool rho_blank = true, damping = false;
  Origin at;
};

struct SpcRec {  // one node entry of SPC / SPC1, or an SPC1 THRU range
  long long sid = 0;
  Ref g;           // list form
  long long last = 0;  // THRU: ids g.id .. last (ids that do not exist are skipped)
  bool range = false;
  ComponentMask c = 0;
  Ref c_field;  // where the components are
  Origin at;
};

struct SpcAddRec {
  long long sid = 0;
  std::vector<Ref> sets;
  Origin at;
};

struct Rbe2Rec {
  long long eid = 0;
  Ref gn;
  ComponentMask cm = 0;
  Ref cm_field;
  std::vector<Ref> gm;
  Origin at;
};

struct Rbe3Rec {
  struct Group {
    double weight = 1;
    ComponentMask c = 0;
    Ref c_field;
    std::vector<Ref> nodes;
  };
  long long eid = 0;
  Ref ref;
  ComponentMask refc = 0;
  Ref refc_field;
  std::vector<Group> groups;
  Origin at;
};

// Parsers. `name` is the card's static name, used in Origin.
GridRec parse_grid(const CardView& c);
GrdsetRec parse_grdset(const CardView& c);
CordRec parse_cord2(const CardView& c, char type, const char* name);
ShellRec parse_shell(const CardView& c, int nodes, const char* name);
BarRec parse_bar(const CardView& c, bool beam, const char* name);
OrientRec parse_orient(const CardView& c, const char* name);
RodRec parse_rod(const CardView& c);
RodRec parse_conrod(const CardView& c);
ElasRec parse_celas(const CardView& c, bool inline_k, const char* name);
Conm2Rec parse_conm2(const CardView& c);
PshellRec parse_pshell(const CardView& c);
LinePropRec parse_pbar(const CardView& c);
LinePropRec parse_pbarl(const CardView& c);
LinePropRec parse_pbeam(const CardView& c);
LinePropRec parse_prod(const CardView& c);
std::vector<PelasRec> parse_pelas(const CardView& c);
Mat1Rec parse_mat1(const CardView& c);
std::vector<SpcRec> parse_spc(const CardView& c);
std::vector<SpcRec> parse_spc1(const CardView& c);
SpcAddRec parse_spcadd(const CardView& c);
Rbe2Rec parse_rbe2(const CardView& c);
Rbe3Rec parse_rbe3(const CardView& c);

// Section properties of the PBARL shapes pdamp knows, in the units of the dimensions.
// Element axes: y = plane 1 (I1 = integral y^2 dA, about z), z = plane 2 (I2 about y).
//   BAR   DIM1 width along z, DIM2 depth along y: A = d1 d2, I1 = d1 d2^3 / 12, I2 = d2 d1^3 / 12,
//         J = a b^3 (1/3 - 0.21 (b/a)(1 - b^4 / (12 a^4))), a = max(d1, d2), b = min (Roark)
//   ROD   DIM1 radius r: A = pi r^2, I1 = I2 = pi r^4 / 4, J = pi r^4 / 2
//   TUBE  DIM1 outer radius ro, DIM2 inner radius ri: A = pi (ro^2 - ri^2), I = pi (ro^4 - ri^4) / 4,
//         J = pi (ro^4 - ri^4) / 2
struct SectionValues {
  double area = 0, i1 = 0, i2 = 0, torsion = 0;
};
SectionValues pbarl_section(const std::string& type, const std::vector<double>& dims);

}  // namespace pdamp::fem::mesh::nastran
