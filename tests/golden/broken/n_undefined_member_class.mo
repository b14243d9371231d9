// vmtc: flatten -m UndefinedMemberClass
// A qualified class name whose last part is missing.
package Types
  type Length = Real(unit = "m");
end Types;

model UndefinedMemberClass
  Types.Lenght x;
end UndefinedMemberClass;

// Result:
// broken/n_undefined_member_class.mo:8:3: error[N001]: 'Types' has no class named 'Lenght'
//  8 |   Types.Lenght x;
//    |   ^~~~~~~~~~~~
// help: did you mean 'Length'?
// 1 error found
// exit: 1
// endResult
