// vmtc: flatten -m ClassRecord
// A record component flattens to one variable per field.
record Point
  Real x;
  Real y;
end Point;

model ClassRecord
  Point p;
equation
  p.x = 1;
  p.y = time;
end ClassRecord;

// Result:
// class ClassRecord
//   Real p.x;
//   Real p.y;
// equation
//   p.x = 1;
//   p.y = time;
// end ClassRecord;
// exit: 0
// endResult
