// vmtc: flatten -m A
// impure and pure function prefixes (pure is the default and is not printed), break inside a
// while-loop, and an external "FORTRAN 77" function (MLS 12.3, 12.9).
impure function f
  input Real x;
  output Real y;
algorithm
  y := 0;
  while true loop
    y := y + 1;
    if y > x then
      break;
    end if;
  end while;
end f;
pure function h
  input Real x;
  output Real y;
external "FORTRAN 77" y = hh(x);
end h;
model A
  Real y = f(time) + h(time);
end A;

// Result:
// impure function f
//   input Real x;
//   output Real y;
// algorithm
//   y := 0;
//   while true loop
//     y := y + 1;
//     if y > x then
//       break;
//     end if;
//   end while;
// end f;
//
// function h
//   input Real x;
//   output Real y;
// external "FORTRAN 77" y = hh(x);
// end h;
//
// class A
//   Real y = f(time) + h(time);
// end A;
// exit: 0
// endResult
