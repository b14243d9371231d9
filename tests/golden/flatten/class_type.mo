// vmtc: flatten -m ClassType
// Short type definitions: attributes of the type become attributes of the variable; a declaration
// modification overrides the type's own (MLS 7.2).
type Length = Real(unit = "m", quantity = "Length");
type Position = Length(min = -10);

model ClassType
  Length l = 1;
  Position p(min = -5) = 2;
end ClassType;

// Result:
// class ClassType
//   Real l(quantity = "Length", unit = "m") = 1;
//   Real p(quantity = "Length", unit = "m", min = -5) = 2;
// end ClassType;
// exit: 0
// endResult
