// vmtc: flatten -m ExtendsRestriction
// Base classes of a kind MLS 7.1.3 forbids: a model extending a package, a record extending a
// model, and a block defined as a short class of a model.
package Constants
  constant Real g = 9.81;
end Constants;
model Body
  Real m = 1;
end Body;
record Data
  extends Body;
end Data;
block Wrapped = Body;
model ExtendsRestriction
  extends Constants;
  Data d;
  Wrapped w;
end ExtendsRestriction;

// Result:
// broken/i_extends_restriction.mo:15:11: error[I005]: model 'ExtendsRestriction' cannot inherit from package 'Constants'
//  15 |   extends Constants;
//     |           ^~~~~~~~~
// help: a model may extend only the kinds of class listed in MLS 7.1.3
// broken/i_extends_restriction.mo:11:11: error[I005]: record 'Data' cannot inherit from model 'Body'
//  11 |   extends Body;
//     |           ^~~~
// help: a record may extend only the kinds of class listed in MLS 7.1.3
// broken/i_extends_restriction.mo:13:17: error[I005]: block 'Wrapped' cannot inherit from model 'Body'
//  13 | block Wrapped = Body;
//     |                 ^~~~
// help: a block may extend only the kinds of class listed in MLS 7.1.3
// 3 errors found
// exit: 1
// endResult
