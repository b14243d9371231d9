// vmtc: flatten -m AttributeType
// The unit attribute is a String (MLS 4.9.1).
model AttributeType
  Real x(unit = 1) = time;
end AttributeType;

// Result:
// broken/t_attribute_type.mo:4:17: error[T020]: attribute 'unit' of 'x' must be String, not Integer
//  4 |   Real x(unit = 1) = time;
//    |                 ^
// 1 error found
// exit: 1
// endResult
