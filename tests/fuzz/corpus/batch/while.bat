n := 1
while n < 100 do n := n * 3 endwhile
print(n)
