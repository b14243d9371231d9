// vmtc: flatten -m Vectorized
// A function with one scalar input called with an array is applied element-wise (MLS 12.4.6):
// sq(v) is {sq(v[1]), sq(v[2]), sq(v[3])}, sq({a, b}) is {sq(a), sq(b)}, and a matrix keeps its
// rows; built-ins such as sin({1, 2} * time) stay vectorized calls.
function sq
  input Real u;
  output Real y;
algorithm
  y := u * u;
end sq;
model Vectorized
  Real v[3] = {1, 2, 3} * time;
  Real m[2, 2] = {{1, 2}, {3, 4}} * time;
  Real x[3] = sq(v);
  Real y[2] = sq({time, 2 * time});
  Real z[2, 2] = sq(m);
  Real s[2] = sin({1, 2} * time);
end Vectorized;

// Result:
// function sq
//   input Real u;
//   output Real y;
// algorithm
//   y := u * u;
// end sq;
//
// class Vectorized
//   Real v[3] = {1, 2, 3} * time;
//   Real m[2, 2] = {{1, 2}, {3, 4}} * time;
//   Real x[3] = {sq(v[1]), sq(v[2]), sq(v[3])};
//   Real y[2] = {sq(time), sq(2 * time)};
//   Real z[2, 2] = {{sq(m[1, 1]), sq(m[1, 2])}, {sq(m[2, 1]), sq(m[2, 2])}};
//   Real s[2] = sin({1, 2} * time);
// end Vectorized;
// exit: 0
// endResult
