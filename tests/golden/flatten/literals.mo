// vmtc: flatten -m NM
// Literals and strings: Real forms (3., .5, 1.5E-7, 1e300) print in a canonical form, an
// Integer beyond 32 bits is kept, escapes in strings and descriptions are re-escaped, a string
// spanning two lines keeps its newline as \n.
model NM "a \"quoted\" description"
  parameter Real a = 0.1 "tab\there";
  parameter Real b = 1e300;
  parameter Real c = 1.5E-7;
  parameter Real d = 3.;
  parameter Real e = .5;
  parameter Integer big = 9007199254740993;
  parameter String s = "line1
line2";
end NM;

// Result:
// class NM "a \"quoted\" description"
//   parameter Real a = 0.1 "tab\there";
//   parameter Real b = 1e+300;
//   parameter Real c = 1.5e-07;
//   parameter Real d = 3.0;
//   parameter Real e = 0.5;
//   parameter Integer big = 9007199254740993;
//   parameter String s = "line1\nline2";
// end NM;
// exit: 0
// endResult
