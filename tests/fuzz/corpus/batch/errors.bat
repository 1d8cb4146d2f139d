a := (1 + 
for i = 1 do
endwhile
b := "unterminated
