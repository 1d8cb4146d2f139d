while TRUE do x := 1 endwhile
