// vmtc: flatten -m ExternalObjectUse
// An ExternalObject with constructor and destructor (MLS 12.9.7): the object is a parameter
// built by the constructor, and it is passed to an external function.
class Table
  extends ExternalObject;
  function constructor
    input String fileName;
    output Table table;
  external "C" table = openTable(fileName) annotation(Library = "table");
  end constructor;
  function destructor
    input Table table;
  external "C" closeTable(table) annotation(Library = "table");
  end destructor;
end Table;

function lookup
  input Table table;
  input Real u;
  output Real y;
external "C" y = tableLookup(table, u) annotation(Library = "table");
end lookup;

model ExternalObjectUse
  parameter Table t = Table("data.txt");
  Real y = lookup(t, time);
end ExternalObjectUse;

// Result:
// class Table
//   extends ExternalObject;
//
//   function constructor
//     input String fileName;
//     output Table table;
//   external "C" table = openTable(fileName) annotation(Library = "table");
//   end constructor;
//
//   function destructor
//     input Table table;
//   external "C" closeTable(table) annotation(Library = "table");
//   end destructor;
//
// end Table;
//
// function lookup
//   input Table table;
//   input Real u;
//   output Real y;
// external "C" y = tableLookup(table, u) annotation(Library = "table");
// end lookup;
//
// class ExternalObjectUse
//   parameter Table t = Table("data.txt");
//   Real y = lookup(t, time);
// end ExternalObjectUse;
// exit: 0
// endResult
