# A problem file with nothing but comments and blank lines.

   
# (refused: exit 2 at 1:1, not planned as an empty problem)
