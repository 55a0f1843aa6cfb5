// A correct helper, included before the broken lines of syntax_error.comp.
float helper_value() {
  return 1.0;
}
