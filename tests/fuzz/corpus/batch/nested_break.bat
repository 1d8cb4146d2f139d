for a := 1 to 9 do
  for b := 1 to a do if b == 3 then break endif endfor
endfor
print(a, " ", b)
