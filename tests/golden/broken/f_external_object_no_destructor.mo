// vmtc: flatten -m NoDestructor
// An ExternalObject needs both a constructor and a destructor (MLS 12.9.7).
class Handle
  extends ExternalObject;
  function constructor
    input String name;
    output Handle h;
  external "C" h = openHandle(name);
  end constructor;
end Handle;

model NoDestructor
  parameter Handle h = Handle("x");
end NoDestructor;

// Result:
// broken/f_external_object_no_destructor.mo:3:7: error[F010]: external object 'Handle' needs both a constructor and a destructor function
//  3 | class Handle
//    |       ^~~~~~
// help: declare 'function constructor' and 'function destructor' inside it (MLS 12.9.7)
// 1 error found
// exit: 1
// endResult
