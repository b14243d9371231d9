// vmtc: flatten -m NonexistentAttribute
// A modification of an attribute Real does not have.
model NonexistentAttribute
  Real x(strat = 1);
end NonexistentAttribute;

// Result:
// broken/m_nonexistent_attribute.mo:4:10: error[M001]: 'strat' is not an attribute of Real
//  4 |   Real x(strat = 1);
//    |          ^~~~~~~~~
// help: the attributes of Real are quantity, unit, displayUnit, min, max, start, fixed, nominal, stateSelect
// 1 error found
// exit: 1
// endResult
