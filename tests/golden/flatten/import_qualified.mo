// vmtc: flatten -m ImportQualified
// Qualified import (import A.B.C; makes C visible), MLS 13.2.1.
package Units
  package SI
    type Voltage = Real(unit = "V");
    constant Real c = 3;
  end SI;
end Units;

model ImportQualified
  import Units.SI;
  SI.Voltage u = SI.c;
end ImportQualified;

// Result:
// class ImportQualified
//   Real u(unit = "V") = 3.0;
// end ImportQualified;
// exit: 0
// endResult
