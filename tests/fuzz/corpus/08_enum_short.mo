type Color = enumeration(red "Red", green, blue) "colors";
type Length = Real(unit = "m", min = 0) "length";
type Vec3 = Real[3];
connector RealInput = input Real "input";
record R
  final constant Real c = 1;
  Color col = Color.red;
end R;
