c := 10
repeat
  c := c - 3
until c < 0
print(c)
