s := "ab"
for i := 1 to 30 do s := s + s endfor
