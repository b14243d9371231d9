// vmtc: flatten -m BlockPin
// A block with a public connector whose variables are neither input nor output (MLS 4.7: every
// variable of a public connector of a block is input or output).
connector Pin
  Real v;
  flow Real i;
end Pin;
block BlockPin
  Pin p;
equation
  p.v = 1;
end BlockPin;

// Result:
// broken/i_block_acausal_connector.mo:9:7: error[I010]: 'p.v' of the public connector 'p' of block 'BlockPin' is neither input nor output
//  9 |   Pin p;
//    |       ^
// help: the connectors of a block carry signals only: declare its variables input or output, or make the block a model (MLS 4.7)
// 1 error found
// exit: 1
// endResult
