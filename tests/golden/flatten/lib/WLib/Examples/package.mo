within WLib;
package Examples
end Examples;
