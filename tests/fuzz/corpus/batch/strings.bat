s := "run"
s := s + 1 + "-" + 2.25
print(s, " ", "a" == "a")
