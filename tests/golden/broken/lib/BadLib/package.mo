package BadLib
end BadLib;
