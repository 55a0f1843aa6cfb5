// Deliberately broken helper: `undeclared_name` on line 4 does not exist.
float bad_helper() {
  float y = 2.0;
  return y * undeclared_name;
}
