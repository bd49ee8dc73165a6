,ame: 
line:
   lengt