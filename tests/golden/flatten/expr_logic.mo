// vmtc: flatten -m ExprLogic
// Relations, and/or/not and if-expressions (MLS 3.5, 3.6.5); 'not' binds tighter than 'and',
// which binds tighter than 'or'.
model ExprLogic
  Real x = time;
  Boolean p = x > 1 and x <= 3 or not x <> 2;
  Boolean q = not (p or x == 0);
  Boolean r = (p or q) and x >= 0;
  Real y = if p then 1 elseif q then 2 else 3;
  Real z = 1 + (if x < 0 then -x else x);
end ExprLogic;

// Result:
// class ExprLogic
//   Real x = time;
//   Boolean p = x > 1 and x <= 3 or not x <> 2;
//   Boolean q = not (p or x == 0);
//   Boolean r = (p or q) and x >= 0;
//   Real y = if p then 1 elseif q then 2 else 3;
//   Real z = 1 + (if x < 0 then -x else x);
// end ExprLogic;
// exit: 0
// endResult
