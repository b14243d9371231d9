// vmtc: flatten -m MA
// Statements in a function: multiple assignment (p, q) := two(x) and with an omitted output
// (, y) := .., assert as a statement, a for-loop over a Real array literal.
function two
  input Real x;
  output Real a;
  output Real b;
algorithm
  a := x;
  b := -x;
end two;
function user
  input Real x;
  output Real y;
protected
  Real p;
  Real q;
algorithm
  (p, q) := two(x);
  (, y) := two(p + q);
  assert(y < 10, "too big");
  for v in {1.0, 2.0} loop
    y := y + v;
  end for;
end user;
model MA
  Real y = user(time);
end MA;

// Result:
// function two
//   input Real x;
//   output Real a;
//   output Real b;
// algorithm
//   a := x;
//   b := -x;
// end two;
//
// function user
//   input Real x;
//   output Real y;
// protected
//   Real p;
//   Real q;
// algorithm
//   (p, q) := two(x);
//   (, y) := two(p + q);
//   assert(y < 10, "too big");
//   for v in {1.0, 2.0} loop
//     y := y + v;
//   end for;
// end user;
//
// class MA
//   Real y = user(time);
// end MA;
// exit: 0
// endResult
