// vmtc: flatten -m DuplicateLiteral
// An enumeration with a literal declared twice (MLS 4.9.5: the literals must be distinct).
type Mode = enumeration(off, on, off);
model DuplicateLiteral
  parameter Mode m = Mode.on;
end DuplicateLiteral;

// Result:
// broken/n_enumeration_duplicate_literal.mo:3:34: error[N002]: enumeration literal 'off' is declared twice in 'Mode'
//  3 | type Mode = enumeration(off, on, off);
//    |                                  ^~~
// help: the literals of an enumeration must have different names (MLS 4.9.5)
// 1 error found
// exit: 1
// endResult
