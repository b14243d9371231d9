within VMT.Control;
block Feedback "Difference of a reference and a feedback signal (control error)"
  extends SI2SO;
equation
  y = u1 - u2;
  annotation(Documentation(info = "<html><p><code>y = u1 - u2</code>: <code>u1</code> is the reference, <code>u2</code> the feedback.</p></html>"));
end Feedback;
