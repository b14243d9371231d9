// vmtc: flatten -m ByteOrderMark flatten/input/byte_order_mark.mo
// flatten/input/byte_order_mark.mo starts with a UTF-8 byte-order mark (EF BB BF), which editors
// may write; it is not part of the Modelica text and is skipped.

// Result:
// class ByteOrderMark
//   Real x(start = 1);
// equation
//   der(x) = -x;
// end ByteOrderMark;
// exit: 0
// endResult
