// vmtc: flatten -m WhenStatementPlacement
// MLS 11.2.7.1: a when-statement is not allowed in an initial algorithm, inside another
// when-statement, or inside a for-, while- or if-statement. One error each.
model WhenStatementPlacement
  discrete Integer n(start = 0);
  discrete Integer m(start = 0);
  discrete Integer k(start = 0);
initial algorithm
  when initial() then
    k := 1;
  end when;
algorithm
  if time > 1 then
    when sample(0, 1) then
      n := pre(n) + 1;
    end when;
  end if;
algorithm
  when time > 2 then
    when time > 3 then
      m := 2;
    end when;
  end when;
end WhenStatementPlacement;

// Result:
// broken/f_when_statement_placement.mo:14:5: error[F020]: a when-statement cannot be inside a for-, while- or if-statement
//  14 |     when sample(0, 1) then
//     |     ^
// help: when-statements belong at the top level of an algorithm section of a model (MLS 11.2.7.1)
// broken/f_when_statement_placement.mo:20:5: error[F020]: a when-statement cannot be inside another when-statement
//  20 |     when time > 3 then
//     |     ^
// help: when-statements belong at the top level of an algorithm section of a model (MLS 11.2.7.1)
// broken/f_when_statement_placement.mo:9:3: error[F020]: a when-statement cannot be in an initial algorithm section
//  9 |   when initial() then
//    |   ^
// help: when-statements belong at the top level of an algorithm section of a model (MLS 11.2.7.1)
// 3 errors found
// exit: 1
// endResult
