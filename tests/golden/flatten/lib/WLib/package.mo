within;
package WLib "a small directory library for the within tests"
  constant Real scale = 10;
end WLib;
