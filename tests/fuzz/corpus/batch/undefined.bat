q := undefined_var
