// vmtc: flatten -m BindingType
// A Real value given to an Integer parameter (MLS 10.6.13 allows only Integer -> Real).
model BindingType
  parameter Integer n = 2.5;
end BindingType;

// Result:
// broken/t_binding_type.mo:4:25: error[T020]: 'n' is Integer but is given a value of type Real
//  4 |   parameter Integer n = 2.5;
//    |                         ^~~
// help: give it a value of its own type (MLS 10.6.13 allows Integer where Real is expected, not the reverse)
// 1 error found
// exit: 1
// endResult
