for k := 0 to 4 do
  if k mod 2 == 1 then continue endif
  print(k)
endfor
print(k)
