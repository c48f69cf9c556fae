# Extra margin added around a link's collision geometry.
string link_name
# In metres.
float64 padding
