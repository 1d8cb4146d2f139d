v := 7.5
if v > 7 and not (v == 8.0) then print("big") else print("small") endif
